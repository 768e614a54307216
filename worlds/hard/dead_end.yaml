stairkit: 1
name: dead_end
description: >
  The robot stands deep in a walled corridor that points at the goal but ends in a wall:
  it must back out 3 m and walk around the outside.
map: {resolution: 0.02, extent: [0.0, 0.0, 6.0, 5.0], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.0], max: [6.0, 5.0]}}
  - {name: wall-south, height: 1.2, rect: {min: [0.4, 1.8], max: [4.2, 2.0]}}
  - {name: wall-north, height: 1.2, rect: {min: [0.4, 3.0], max: [4.2, 3.2]}}
  - {name: wall-end, height: 1.2, rect: {min: [4.0, 2.0], max: [4.2, 3.0]}}
start: {left: [3.4, 2.625, 0.0], right: [3.4, 2.375, 0.0], support: right}
goal: {center: [5.2, 2.5], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
