stairkit: 1
name: three_flights
description: >
  Three generated flights of two 0.30 m x 0.15 m steps, each landing turning 90 degrees to the
  left (a U made of two L turns), from a floor to a top at 0.90 m above it.
map: {resolution: 0.02, extent: [0.0, 0.0, 3.4, 3.4], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.5], max: [1.5, 1.5]}}
  - {name: top, height: 0.90, rect: {min: [0.3, 2.1], max: [1.5, 3.1]}}
generate:
  - stairs: {name: s, start: [1.5, 1.0], yaw: 0.0, width: 1.0, tread: 0.30, rise: 0.15, from: 0.0, flights: [2, 2, 2], landing: 1.0, layout: L}
start: {left: [0.6, 1.125, 0.0], right: [0.6, 0.875, 0.0], support: right}
goal: {center: [0.8, 2.6], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
