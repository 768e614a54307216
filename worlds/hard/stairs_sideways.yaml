stairkit: 1
name: stairs_sideways
description: >
  The same stairs (0.30 m treads, 0.16 m rises) rise to the robot's left: it faces +x and
  the flight climbs +y, up to a landing.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.0, 4.6], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.0], max: [4.0, 1.6]}}
  - name: stairs
    stairs: {start: [2.0, 1.6], yaw: 1.5707963267948966, width: 1.4, tread: 0.30, rise: 0.16, steps: 4, from: 0.0}
  - {name: landing, height: 0.64, rect: {min: [1.3, 2.8], max: [2.7, 4.2]}}
start: {left: [1.6, 0.925, 0.0], right: [1.6, 0.675, 0.0], support: right}
goal: {center: [2.0, 3.5], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (not met by every
  # world yet: docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
