stairkit: 1
name: l_stairs
description: >
  L-shaped stairs: four 0.30 m x 0.15 m steps along +x to a square landing, then four more
  along +y to the top.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.4, 4.2], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.5], max: [1.5, 1.5]}}
  - name: flight-1
    stairs: {start: [1.5, 1.0], yaw: 0.0, width: 1.0, tread: 0.30, rise: 0.15, steps: 4, from: 0.0}
  - {name: landing, height: 0.60, rect: {min: [2.7, 0.5], max: [3.9, 1.7]}}
  - name: flight-2
    stairs: {start: [3.3, 1.7], yaw: 1.5707963267948966, width: 1.2, tread: 0.30, rise: 0.15, steps: 4, from: 0.60}
  - {name: top, height: 1.20, rect: {min: [2.7, 2.9], max: [3.9, 4.0]}}
start: {left: [0.6, 1.125, 0.0], right: [0.6, 0.875, 0.0], support: right}
goal: {center: [3.3, 3.45], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
