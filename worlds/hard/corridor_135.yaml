stairkit: 1
name: corridor_135
description: >
  A 1.0 m corridor over a pit, 12 m long, that turns by 135 degrees to the left and then by
  135 degrees to the right, with a 0.58 m door (1 m walls) in its last leg.
map: {resolution: 0.02, extent: [0.0, 0.0, 5.6, 4.6], base: hole}
patches:
  - {name: leg-1, height: 0.0, rect: {min: [0.0, 0.5], max: [3.9, 1.5]}}
  - {name: leg-2, height: 0.0, rect: {center: [1.986, 2.414], size: [5.0, 1.0], yaw: 2.356194490192345}}
  - {name: leg-3, height: 0.0, rect: {min: [0.072, 3.328], max: [5.4, 4.328]}}
  - {name: door-south, height: 1.0, rect: {min: [4.1, 3.328], max: [4.3, 3.538]}}
  - {name: door-north, height: 1.0, rect: {min: [4.1, 4.118], max: [4.3, 4.328]}}
start: {left: [0.5, 1.125, 0.0], right: [0.5, 0.875, 0.0], support: right}
goal: {center: [5.0, 3.828], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
