stairkit: 1
name: rod
description: >
  Paper Fig. 7, "Rod": a thin straight rod (2 cm wide, 5 cm high) across the whole
  platform, too narrow to step on, must be stepped over before ascending and descending a
  staircase (8 cm steps) to reach the goal, next to a tall block. The robot starts
  straight, facing the rod. Crates stand aside.
map:
  resolution: 0.02
  extent: [-0.8, -1.8, 4.2, 1.8]
  base: 0.0
patches:
  - {name: rod, rect: {min: [0.50, -1.8], max: [0.52, 1.8]}, height: 0.05}
  - name: stairs-up
    stairs: {start: [0.9, 0.0], yaw: 0.0, width: 3.6, tread: 0.5, rise: 0.08, steps: 2, from: 0.0}
  - name: stairs-down
    stairs: {start: [1.9, 0.0], yaw: 0.0, width: 3.6, tread: 0.5, rise: -0.08, steps: 1, from: 0.16}
  - {name: crate-1, rect: {min: [-0.5, -1.6], max: [-0.1, -1.2]}, height: 0.6}
  - {name: crate-2, rect: {min: [-0.1, -1.4], max: [0.3, -1.0]}, height: 0.6}
  - {name: block, rect: {min: [2.7, -0.1], max: [3.0, 0.2]}, height: 0.8}
  - {name: crate-3, rect: {min: [3.7, 1.2], max: [4.1, 1.6]}, height: 0.6}
  - {name: crate-4, rect: {min: [3.6, -1.7], max: [4.0, -1.3]}, height: 0.6}
start:
  # standing straight, facing the rod (+x), as in Fig. 8; the catalogue's longest forward
  # step (0.20 m) cannot straddle the rod head-on, so the planner turns to cross it
  left: [-0.3, 0.725, 0.0]
  right: [-0.3, 0.475, 0.0]
  support: right
goal: {center: [2.6, -0.8], radius: 0.5}
planner: {criterion: steps, budget: 5.0, seed: 0}
expect:
  plan: {criterion: steps, iterations: 20000, seeds: [0, 1, 2], success_rate: 1.0, max_cost: 30}
  simulate: {reaches_goal: true, falls: false}
