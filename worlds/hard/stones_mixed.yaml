stairkit: 1
name: stones_mixed
description: >
  0.44 m stones with 0.06 m gaps at 0.0, 0.08 and 0.16 m over a pit (the kind of field
  issue 8 reports an exhaustive search proving unsolvable for HRP-4's catalogue).
map: {resolution: 0.02, extent: [0.0, 0.0, 4.4, 2.6], base: hole}
patches:
  - {name: start-pad, height: 0.0, rect: {min: [0.0, 0.0], max: [1.2, 2.6]}}
  - {name: stone-0-0, height: 0.00, rect: {min: [1.26, 0.06], max: [1.70, 0.50]}}
  - {name: stone-0-1, height: 0.16, rect: {min: [1.26, 0.56], max: [1.70, 1.00]}}
  - {name: stone-0-2, height: 0.08, rect: {min: [1.26, 1.06], max: [1.70, 1.50]}}
  - {name: stone-0-3, height: 0.00, rect: {min: [1.26, 1.56], max: [1.70, 2.00]}}
  - {name: stone-0-4, height: 0.16, rect: {min: [1.26, 2.06], max: [1.70, 2.50]}}
  - {name: stone-1-0, height: 0.08, rect: {min: [1.76, 0.06], max: [2.20, 0.50]}}
  - {name: stone-1-1, height: 0.00, rect: {min: [1.76, 0.56], max: [2.20, 1.00]}}
  - {name: stone-1-2, height: 0.16, rect: {min: [1.76, 1.06], max: [2.20, 1.50]}}
  - {name: stone-1-3, height: 0.08, rect: {min: [1.76, 1.56], max: [2.20, 2.00]}}
  - {name: stone-1-4, height: 0.00, rect: {min: [1.76, 2.06], max: [2.20, 2.50]}}
  - {name: stone-2-0, height: 0.16, rect: {min: [2.26, 0.06], max: [2.70, 0.50]}}
  - {name: stone-2-1, height: 0.08, rect: {min: [2.26, 0.56], max: [2.70, 1.00]}}
  - {name: stone-2-2, height: 0.00, rect: {min: [2.26, 1.06], max: [2.70, 1.50]}}
  - {name: stone-2-3, height: 0.16, rect: {min: [2.26, 1.56], max: [2.70, 2.00]}}
  - {name: stone-2-4, height: 0.08, rect: {min: [2.26, 2.06], max: [2.70, 2.50]}}
  - {name: stone-3-0, height: 0.00, rect: {min: [2.76, 0.06], max: [3.20, 0.50]}}
  - {name: stone-3-1, height: 0.16, rect: {min: [2.76, 0.56], max: [3.20, 1.00]}}
  - {name: stone-3-2, height: 0.08, rect: {min: [2.76, 1.06], max: [3.20, 1.50]}}
  - {name: stone-3-3, height: 0.00, rect: {min: [2.76, 1.56], max: [3.20, 2.00]}}
  - {name: stone-3-4, height: 0.16, rect: {min: [2.76, 2.06], max: [3.20, 2.50]}}
  - {name: goal-pad, height: 0.0, rect: {min: [3.26, 0.0], max: [4.4, 2.6]}}
start: {left: [0.6, 1.425, 0.0], right: [0.6, 1.175, 0.0], support: right}
goal: {center: [3.9, 1.3], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
