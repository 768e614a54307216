stairkit: 1
name: corridor_yaw
description: >
  A 0.9 m corridor between 1 m walls at a yaw of 0.8 rad, over a pit: the robot turns into
  it from an axis-aligned start pad and walks its length to a pad at its far end.
map: {resolution: 0.02, extent: [0.0, 0.0, 5.2, 5.0], base: hole}
patches:
  - {name: start-pad, height: 0.0, rect: {min: [0.0, 0.0], max: [2.0, 2.0]}}
  - {name: corridor, height: 0.0, rect: {center: [2.645, 2.076], size: [3.4, 1.3], yaw: 0.8}}
  - {name: wall-left, height: 1.0, rect: {center: [2.251, 2.459], size: [3.0, 0.2], yaw: 0.8}}
  - {name: wall-right, height: 1.0, rect: {center: [3.039, 1.693], size: [3.0, 0.2], yaw: 0.8}}
  - {name: goal-pad, height: 0.0, rect: {center: [4.109, 3.582], size: [1.2, 1.2], yaw: 0.8}}
start: {left: [0.8, 1.125, 0.0], right: [0.8, 0.875, 0.0], support: right}
goal: {center: [4.109, 3.582], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
