stairkit: 1
name: stairs_yaw_1p1
description: >
  Four stairs of 0.29 m treads and 0.15 m rises at a yaw of 1.1 rad (63 degrees) from an
  axis-aligned floor, up to a landing turned with them; the robot starts facing +x.
map: {resolution: 0.02, extent: [0.0, 0.0, 4.4, 4.0], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.0], max: [4.4, 1.4]}}
  - name: stairs
    stairs: {start: [2.0, 1.2], yaw: 1.1, width: 1.2, tread: 0.29, rise: 0.15, steps: 4, from: 0.0}
  - {name: landing, height: 0.60, rect: {center: [2.798, 2.769], size: [1.2, 1.2], yaw: 1.1}}
start: {left: [0.8, 0.825, 0.0], right: [0.8, 0.575, 0.0], support: right}
goal: {center: [2.798, 2.769], radius: 0.3}
expect:
  # The goal of issue 8 for the default planner: 95% of 20 seeds at 5 s (docs/results.md, "Hard worlds").
  plan: {criterion: steps, budget: 5.0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], success_rate: 0.95}
