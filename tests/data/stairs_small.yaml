stairkit: 1
name: stairs_small
description: Small test world; flat start, three 8 cm steps up, a landing, three down, goal.
map:
  resolution: 0.02
  extent: [-0.4, -0.8, 3.8, 0.8]
  base: 0.0
patches:
  - name: up
    stairs: {start: [0.5, 0.0], yaw: 0.0, width: 1.6, tread: 0.3, rise: 0.08, steps: 3, from: 0.0}
  - {name: landing, rect: {min: [1.4, -0.8], max: [2.0, 0.8]}, height: 0.24}
  - name: down
    stairs: {start: [2.0, 0.0], yaw: 0.0, width: 1.6, tread: 0.3, rise: -0.08, steps: 3, from: 0.24}
start:
  left: [0.0, 0.125, 0.0]
  right: [0.0, -0.125, 0.0]
  support: right
goal: {center: [3.3, 0.0], radius: 0.5}
planner: {criterion: steps, budget: 2.0, seed: 0}
expect:
  plan: {criterion: steps, budget: 2.0, seeds: [0], success_rate: 1.0, max_cost: 40}
  simulate: {reaches_goal: true, falls: false}
