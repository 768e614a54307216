stairkit: 1
name: wall_small
description: >
  Regression fixture: flat ground with a wall beside the straight path to the goal.
  Tests move the wall onto that path and expect the golden plan check to catch it.
map:
  resolution: 0.02
  extent: [-0.5, -0.8, 2.3, 0.8]
  base: 0.0
patches:
  - {name: wall, rect: {min: [0.7, 0.55], max: [0.9, 0.8]}, height: 0.6}
start:
  left: [0.0, 0.125, 0.0]
  right: [0.0, -0.125, 0.0]
  support: right
goal: {center: [1.6, 0.0], radius: 0.4}
planner: {criterion: steps, seed: 0}
expect:
  plan: {iterations: 1500, seeds: [0, 1], success_rate: 1.0, max_cost: 15}
