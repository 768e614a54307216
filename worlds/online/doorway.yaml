stairkit: 1
name: doorway
description: >
  An ordinary room walked on-line, as a new user would try it: two rooms joined by a
  1.0 m doorway (the body cylinder is 0.5 m across); at t = 3 s a crate is put on the
  floor beyond the doorway, on the straight line to the goal.
map:
  resolution: 0.02
  extent: [0.0, 0.0, 6.0, 4.0]
  base: 0.0
patches:
  - {name: wall-south, rect: {min: [0.0, 0.0], max: [6.0, 0.2]}, height: 1.2}
  - {name: wall-north, rect: {min: [0.0, 3.8], max: [6.0, 4.0]}, height: 1.2}
  - {name: wall-west, rect: {min: [0.0, 0.0], max: [0.2, 4.0]}, height: 1.2}
  - {name: wall-east, rect: {min: [5.8, 0.0], max: [6.0, 4.0]}, height: 1.2}
  # the dividing wall, with a 1.0 m doorway at y 1.5 to 2.5
  - {name: divider-south, rect: {min: [2.9, 0.2], max: [3.1, 1.5]}, height: 1.2}
  - {name: divider-north, rect: {min: [2.9, 2.5], max: [3.1, 3.8]}, height: 1.2}
start:
  left: [1.0, 2.125, 0.0]
  right: [1.0, 1.875, 0.0]
  support: right
goal: {center: [5.0, 2.0], radius: 0.4}
planner: {criterion: steps, budget: 1.0, seed: 0}
events:
  - {at: 3.0, add: {name: crate, rect: {min: [3.8, 1.7], max: [4.2, 2.3]}, height: 0.5}}
expect:
  # Physics, seed 0, 1500 iterations per invocation (deterministic): 26 steps on main 6f48b96.
  simulate: {online: true, mode: physics, iterations: 1500, reaches_goal: true, falls: false,
             landings_valid: true, steps: [1, 35]}
