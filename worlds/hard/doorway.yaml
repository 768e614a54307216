stairkit: 1
name: doorway
description: >
  A 1.5 m wall across the room with a doorway 0.56 m wide: 6 cm wider than the body
  cylinder (radius 0.25 m), so the stance midpoint must stay within 3 cm of its axis.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.4, 3.0], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.0], max: [4.4, 3.0]}}
  - {name: wall-south, height: 1.5, rect: {min: [2.0, 0.0], max: [2.2, 1.22]}}
  - {name: wall-north, height: 1.5, rect: {min: [2.0, 1.78], max: [2.2, 3.0]}}
start: {left: [0.8, 1.625, 0.0], right: [0.8, 1.375, 0.0], support: right}
goal: {center: [3.6, 1.5], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
