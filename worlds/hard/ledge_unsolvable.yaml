stairkit: 1
name: ledge_unsolvable
description: >
  The goal is on a 0.30 m ledge with no stairs: every rise between two footsteps is at most
  0.16 m (R2), so no plan exists; `stairkit plan` proves it at once and says why.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.0, 3.0], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.0], max: [4.0, 3.0]}}
  - {name: ledge, height: 0.30, rect: {min: [2.4, 0.0], max: [4.0, 3.0]}}
start: {left: [0.8, 1.625, 0.0], right: [0.8, 1.375, 0.0], support: right}
goal: {center: [3.2, 1.5], radius: 0.3}
expect:
  # No plan exists (distance-field proof): the planner must fail, at once (tests/planner).
  plan: {criterion: steps, budget: 1.0, seeds: [0], success_rate: 0.0, max_cost: 0}
