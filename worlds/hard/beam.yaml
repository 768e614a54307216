stairkit: 1
name: beam
description: >
  A 0.40 m beam, 2.4 m long, bridging a pit: just wide enough for the two enlarged soles
  side by side (0.15 m each, at least 0.20 m apart), not for turning on it.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.8, 2.0], base: hole}
patches:
  - {name: start-pad, height: 0.0, rect: {min: [0.0, 0.0], max: [1.2, 2.0]}}
  - {name: beam, height: 0.0, rect: {min: [1.2, 0.8], max: [3.6, 1.2]}}
  - {name: goal-pad, height: 0.0, rect: {min: [3.6, 0.4], max: [4.8, 1.6]}}
start: {left: [0.6, 1.125, 0.0], right: [0.6, 0.875, 0.0], support: right}
goal: {center: [4.2, 1.0], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
