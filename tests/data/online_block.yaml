stairkit: 1
name: online_block
description: >
  On-line test world: flat ground, the goal 2.4 m ahead. At t = 2 s a 0.5 m block appears
  across the straight line to the goal (world events): the robot must walk around it.
map:
  resolution: 0.02
  extent: [-0.5, -1.3, 3.3, 1.3]
  base: 0.0
patches: []
start:
  left: [0.0, 0.125, 0.0]
  right: [0.0, -0.125, 0.0]
  support: right
goal: {center: [2.4, 0.0], radius: 0.4}
planner: {criterion: steps, budget: 1.0, seed: 0}
events:
  - {at: 2.0, add: {name: block, rect: {min: [1.0, -0.6], max: [1.4, 0.6]}, height: 0.5}}
