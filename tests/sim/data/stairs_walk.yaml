stairkit: 1
name: stairs_walk
description: >
  Test world of the simulation: three 8 cm steps up (0.35 m treads), a 0.7 m platform,
  three steps down, matching stairkit.sim.demo_plans.STAIRS and stairs_plan().
map:
  resolution: 0.02
  extent: [-0.8, -1.0, 4.2, 1.0]
  base: 0.0
patches:
  - name: up
    stairs: {start: [0.6, 0.0], yaw: 0.0, width: 2.0, tread: 0.35, rise: 0.08, steps: 3, from: 0.0}
  - {name: platform, rect: {min: [1.65, -1.0], max: [2.35, 1.0]}, height: 0.24}
  - name: down
    stairs: {start: [2.35, 0.0], yaw: 0.0, width: 2.0, tread: 0.35, rise: -0.08, steps: 3, from: 0.24}
start:
  left: [0.0, 0.125, 0.0]
  right: [0.0, -0.125, 0.0]
  support: left
goal: {center: [3.225, 0.0], radius: 0.5}
