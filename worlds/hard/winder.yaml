stairkit: 1
name: winder
description: >
  A quarter-turn winder: two straight 0.30 m x 0.15 m steps along +x, three wedge-shaped
  treads (polygons) turning 90 degrees about the inner corner, two straight steps along +y.
map: {resolution: 0.02, extent: [0.0, 0.0, 3.6, 3.6], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.5], max: [1.5, 1.5]}}
  - name: flight-1
    stairs: {start: [1.5, 1.0], yaw: 0.0, width: 1.0, tread: 0.30, rise: 0.15, steps: 2, from: 0.0}
  - {name: wedge-1, height: 0.45, polygon: [[2.1, 1.5], [2.1, 0.5], [2.6774, 0.5]]}
  - {name: wedge-2, height: 0.60, polygon: [[2.1, 1.5], [2.6774, 0.5], [3.1, 0.5], [3.1, 0.9226]]}
  - {name: wedge-3, height: 0.75, polygon: [[2.1, 1.5], [3.1, 0.9226], [3.1, 1.5]]}
  - name: flight-2
    stairs: {start: [2.6, 1.5], yaw: 1.5707963267948966, width: 1.0, tread: 0.30, rise: 0.15, steps: 2, from: 0.75}
  - {name: top, height: 1.05, rect: {min: [2.1, 2.1], max: [3.1, 3.1]}}
start: {left: [0.6, 1.125, 0.0], right: [0.6, 0.875, 0.0], support: right}
goal: {center: [2.6, 2.6], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
