stairkit: 1
name: causeway_yaw
description: >
  A causeway at a yaw of 0.6 rad over a pit, reached by stairs of 0.30 m treads and
  0.15 m rises along the same yaw: nothing is aligned with the grid or the start stance.
map: {resolution: 0.02, extent: [0.0, 0.0, 5.0, 4.0], base: hole}
patches:
  - {name: start-pad, height: 0.0, rect: {min: [0.0, 0.0], max: [1.8, 2.0]}}
  - name: stairs
    stairs: {start: [1.5, 1.0], yaw: 0.6, width: 1.2, tread: 0.30, rise: 0.15, steps: 4, from: 0.0}
  - {name: causeway, height: 0.60, rect: {center: [3.3154, 2.2422], size: [2.0, 1.2], yaw: 0.6}}
start: {left: [0.6, 1.125, 0.0], right: [0.6, 0.875, 0.0], support: right}
goal: {center: [3.728, 2.524], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
