stairkit: 1
name: stairs_from_walkway
description: >
  A 0.70 m walkway over a pit along +x; halfway along it, stairs of 0.30 m treads and
  0.15 m rises leave its left side (+y) up to a landing: the robot turns on the walkway.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.0, 3.6], base: hole}
patches:
  - {name: walkway, height: 0.0, rect: {min: [0.0, 0.6], max: [4.0, 1.3]}}
  - name: stairs
    stairs: {start: [2.4, 1.3], yaw: 1.5707963267948966, width: 1.0, tread: 0.30, rise: 0.15, steps: 4, from: 0.0}
  - {name: landing, height: 0.60, rect: {min: [1.9, 2.5], max: [2.9, 3.5]}}
start: {left: [0.5, 1.075, 0.0], right: [0.5, 0.825, 0.0], support: right}
goal: {center: [2.4, 3.0], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
