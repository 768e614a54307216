stairkit: 1
name: switchback
description: >
  Switchback stairs: a flight of four 0.30 m x 0.15 m steps up to a landing, a U-turn, and a
  second flight back above the first, separated from it by a wall.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.4, 3.0], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.4], max: [1.5, 1.4]}}
  - name: flight-1
    stairs: {start: [1.5, 0.9], yaw: 0.0, width: 1.0, tread: 0.30, rise: 0.15, steps: 4, from: 0.0}
  - {name: landing, height: 0.60, rect: {min: [2.7, 0.4], max: [3.9, 2.6]}}
  - name: flight-2
    stairs: {start: [2.7, 2.1], yaw: 3.141592653589793, width: 1.0, tread: 0.30, rise: 0.15, steps: 4, from: 0.60}
  - {name: top, height: 1.20, rect: {min: [0.3, 1.6], max: [1.5, 2.6]}}
  - {name: wall, height: 2.0, rect: {min: [0.3, 1.4], max: [2.7, 1.6]}}
start: {left: [0.6, 1.025, 0.0], right: [0.6, 0.775, 0.0], support: right}
goal: {center: [0.9, 2.1], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
