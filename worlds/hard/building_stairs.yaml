stairkit: 1
name: building_stairs
description: >
  Building stairs for the long-step robot variant (robots/hrp4-long): a flight of six
  0.30 m treads and 0.16 m rises, a 1.2 m landing, six treads down, climbed facing forward.
map: {resolution: 0.02, extent: [0.0, 0.0, 8.0, 2.0], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.4], max: [8.0, 1.6]}}
  - name: flight-up
    stairs: {start: [1.6, 1.0], yaw: 0.0, width: 1.2, tread: 0.30, rise: 0.16, steps: 6, from: 0.0}
  - {name: landing, height: 0.96, rect: {min: [3.4, 0.4], max: [4.6, 1.6]}}
  - name: flight-down
    stairs: {start: [4.6, 1.0], yaw: 0.0, width: 1.2, tread: 0.30, rise: -0.16, steps: 6, from: 0.96}
start: {left: [0.8, 1.125, 0.0], right: [0.8, 0.875, 0.0], support: right}
goal: {center: [7.2, 1.0], radius: 0.3}
robot: hrp4-long
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
