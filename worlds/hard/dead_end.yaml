stairkit: 1
name: dead_end
description: >
  The robot stands deep in a walled corridor that points at the goal but ends in a wall:
  it must back out 3 m and walk around the outside, past the west end of a wall with
  1.4 m of floor beside it.
# The floor reached x = 0 until 2026-12-24 (body10): the way round was then a 0.4 m squeeze
# between the wall ends (x 0.4) and the map's edge, which the paper's 0.50 m body cylinder
# passed only side-stepping with its axis 0.25 m from the wall end, facing it, and which the
# robot's body volume (R3, 0.15 m ahead and 0.09 m behind along the stance heading,
# docs/planner.md) does not fit, though the robot walks it side-stepping (docs/worlds.md,
# "dead_end"). The world is meant to test backing out of a dead end, not that squeeze:
# the floor now starts at x = -1.0.
map: {resolution: 0.02, extent: [-1.0, 0.0, 6.0, 5.0], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [-1.0, 0.0], max: [6.0, 5.0]}}
  - {name: wall-south, height: 1.2, rect: {min: [0.4, 1.8], max: [4.2, 2.0]}}
  - {name: wall-north, height: 1.2, rect: {min: [0.4, 3.0], max: [4.2, 3.2]}}
  - {name: wall-end, height: 1.2, rect: {min: [4.0, 2.0], max: [4.2, 3.0]}}
start: {left: [3.4, 2.625, 0.0], right: [3.4, 2.375, 0.0], support: right}
goal: {center: [5.2, 2.5], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
