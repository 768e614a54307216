stairkit: 1
name: stairs_head_on
description: >
  Building-like stairs (0.30 m treads, 0.15 m rises, four steps) straight ahead of the robot,
  up to a landing. The catalogue's longest forward step (0.20 m) is shorter than a tread, so
  HRP-4 cannot climb facing forward: it must turn the feet across the treads.
map: {resolution: 0.02, extent: [0.0, 0.0, 5.0, 3.0], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.0], max: [5.0, 3.0]}}
  - name: stairs
    stairs: {start: [2.0, 1.5], yaw: 0.0, width: 1.4, tread: 0.30, rise: 0.15, steps: 4, from: 0.0}
  - {name: landing, height: 0.60, rect: {min: [3.2, 0.8], max: [4.6, 2.2]}}
start: {left: [0.8, 1.625, 0.0], right: [0.8, 1.375, 0.0], support: right}
goal: {center: [3.9, 1.5], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
