stairkit: 1
name: descent_first
description: >
  The robot starts on a 0.60 m platform and must first go down four generated steps of
  0.30 m treads and 0.15 m drops, then turn left on the floor to the goal.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.4, 3.0], base: hole}
patches:
  - {name: platform, height: 0.60, rect: {min: [0.0, 0.0], max: [1.6, 1.6]}}
  - {name: floor, height: 0.0, rect: {min: [2.8, 0.0], max: [4.4, 3.0]}}
generate:
  - stairs: {name: down, start: [1.6, 0.8], yaw: 0.0, width: 1.2, tread: 0.30, rise: -0.15, from: 0.60, flights: [4]}
start: {left: [0.6, 0.925, 0.0], right: [0.6, 0.675, 0.0], support: right}
goal: {center: [3.6, 2.4], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
