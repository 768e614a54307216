stairkit: 1
name: flat_small
description: Small test world; flat ground, the goal 1.5 m ahead.
map:
  resolution: 0.02
  extent: [-0.5, -0.6, 2.3, 0.6]
  base: 0.0
patches: []
start:
  left: [0.0, 0.125, 0.0]
  right: [0.0, -0.125, 0.0]
  support: right
goal: {center: [1.6, 0.0], radius: 0.5}
planner: {criterion: steps, budget: .inf, seed: 0}
expect:
  plan: {criterion: steps, budget: 1.0, seeds: [0], success_rate: 1.0, max_cost: 15}
  simulate: {reaches_goal: true, falls: false}
