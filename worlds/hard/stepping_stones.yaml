stairkit: 1
name: stepping_stones
description: >
  A pit crossed on 0.45 m square stones with 0.05 m gaps, at 0.0, 0.05 and 0.10 m.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.4, 2.6], base: hole}
patches:
  - {name: start-pad, height: 0.0, rect: {min: [0.0, 0.0], max: [1.2, 2.6]}}
  - {name: stone-0-0, height: 0.00, rect: {min: [1.25, 0.05], max: [1.70, 0.50]}}
  - {name: stone-0-1, height: 0.10, rect: {min: [1.25, 0.55], max: [1.70, 1.00]}}
  - {name: stone-0-2, height: 0.05, rect: {min: [1.25, 1.05], max: [1.70, 1.50]}}
  - {name: stone-0-3, height: 0.00, rect: {min: [1.25, 1.55], max: [1.70, 2.00]}}
  - {name: stone-0-4, height: 0.10, rect: {min: [1.25, 2.05], max: [1.70, 2.50]}}
  - {name: stone-1-0, height: 0.05, rect: {min: [1.75, 0.05], max: [2.20, 0.50]}}
  - {name: stone-1-1, height: 0.00, rect: {min: [1.75, 0.55], max: [2.20, 1.00]}}
  - {name: stone-1-2, height: 0.10, rect: {min: [1.75, 1.05], max: [2.20, 1.50]}}
  - {name: stone-1-3, height: 0.05, rect: {min: [1.75, 1.55], max: [2.20, 2.00]}}
  - {name: stone-1-4, height: 0.00, rect: {min: [1.75, 2.05], max: [2.20, 2.50]}}
  - {name: stone-2-0, height: 0.10, rect: {min: [2.25, 0.05], max: [2.70, 0.50]}}
  - {name: stone-2-1, height: 0.05, rect: {min: [2.25, 0.55], max: [2.70, 1.00]}}
  - {name: stone-2-2, height: 0.00, rect: {min: [2.25, 1.05], max: [2.70, 1.50]}}
  - {name: stone-2-3, height: 0.10, rect: {min: [2.25, 1.55], max: [2.70, 2.00]}}
  - {name: stone-2-4, height: 0.05, rect: {min: [2.25, 2.05], max: [2.70, 2.50]}}
  - {name: stone-3-0, height: 0.00, rect: {min: [2.75, 0.05], max: [3.20, 0.50]}}
  - {name: stone-3-1, height: 0.10, rect: {min: [2.75, 0.55], max: [3.20, 1.00]}}
  - {name: stone-3-2, height: 0.05, rect: {min: [2.75, 1.05], max: [3.20, 1.50]}}
  - {name: stone-3-3, height: 0.00, rect: {min: [2.75, 1.55], max: [3.20, 2.00]}}
  - {name: stone-3-4, height: 0.10, rect: {min: [2.75, 2.05], max: [3.20, 2.50]}}
  - {name: goal-pad, height: 0.0, rect: {min: [3.25, 0.0], max: [4.4, 2.6]}}
start: {left: [0.6, 1.425, 0.0], right: [0.6, 1.175, 0.0], support: right}
goal: {center: [3.9, 1.3], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
