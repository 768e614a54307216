stairkit: 1
name: gap_unsolvable
description: >
  A 0.24 m trench across the whole floor: the widest step across it (0.32 m between the
  sole centres sideways, R2) minus the 0.15 m enlarged sole crosses 0.17 m at most, so
  no plan exists; `stairkit plan` should prove it at once and say why.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.0, 3.0], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.0], max: [4.0, 3.0]}}
  - {name: trench, height: hole, rect: {min: [1.9, 0.0], max: [2.14, 3.0]}}
start: {left: [0.8, 1.625, 0.0], right: [0.8, 1.375, 0.0], support: right}
goal: {center: [3.2, 1.5], radius: 0.3}
expect:
  # No plan exists: the planner must fail, at once (tests/planner).
  plan: {criterion: steps, budget: 1.0, seeds: [0], success_rate: 0.0, max_cost: 0}
