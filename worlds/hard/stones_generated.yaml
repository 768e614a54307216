stairkit: 1
name: stones_generated
description: >
  A generated, seeded field of 0.42 m stones, 0.08 m gaps along x and 0.06 m across, at
  heights 0.00-0.16 m over a pit, between two pads 0.08 m from the field.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.4, 2.4], base: hole}
patches:
  - {name: start-pad, height: 0.0, rect: {min: [0.0, 0.0], max: [1.16, 2.4]}}
  - {name: goal-pad, height: 0.0, rect: {min: [3.24, 0.0], max: [4.4, 2.4]}}
generate:
  - stones: {name: stone, min: [1.2, 0.0], max: [3.2, 2.4], size: 0.42, gap: [0.08, 0.06], height: 0.08, jitter: 0.08, seed: 11, ground: hole}
start: {left: [0.6, 1.325, 0.0], right: [0.6, 1.075, 0.0], support: right}
goal: {center: [3.8, 1.2], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
