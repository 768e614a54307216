stairkit: 1
name: platform_far_side
description: >
  A 0.45 m platform between the robot and nothing: its only stairs (0.30 m treads, 0.15 m
  rises) are on the far side, so the robot walks around the platform, then climbs.
map: {resolution: 0.02, extent: [0.0, 0.0, 5.6, 4.0], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.0], max: [5.6, 4.0]}}
  - {name: platform, height: 0.45, rect: {min: [1.8, 1.0], max: [3.4, 3.0]}}
  - name: stairs
    stairs: {start: [4.3, 2.0], yaw: 3.141592653589793, width: 1.4, tread: 0.30, rise: 0.15, steps: 3, from: 0.0}
start: {left: [0.6, 2.125, 0.0], right: [0.6, 1.875, 0.0], support: right}
goal: {center: [2.6, 2.0], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
