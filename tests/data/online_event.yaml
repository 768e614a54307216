stairkit: 1
name: online_event
description: >
  Short on-line test world for physics walks: flat ground, the goal 1.8 m ahead. At
  t = 1.5 s (while the robot takes its first step) a 0.3 m crate appears across the south
  half of the straight line (a world event): the robot keeps to the north.
map:
  resolution: 0.02
  extent: [-0.5, -0.8, 2.5, 0.8]
  base: 0.0
patches: []
start:
  left: [0.0, 0.125, 0.0]
  right: [0.0, -0.125, 0.0]
  support: right
goal: {center: [1.8, 0.25], radius: 0.4}
planner: {criterion: steps, budget: 1.0, seed: 0}
events:
  - {at: 1.5, add: {name: crate, rect: {min: [0.8, -0.8], max: [1.1, 0.05]}, height: 0.3}}
expect:
  simulate: {online: true, reaches_goal: true, falls: false}
