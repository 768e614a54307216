stairkit: 1
name: corridor
description: >
  Paper Fig. 7, "Corridor": a walled square room. The robot starts at the closed end of a
  corridor that opens southwards onto a staircase of three treads with side rails (8 cm
  steps: up two, down one, then down to the floor) and crates on its treads; it walks out
  of the corridor, over the staircase, and turns west to the goal, as in Fig. 8. The room
  east of the corridor is a dead end, the room west of it is closed off, and crates close
  the way round the staircase on the east.
map:
  resolution: 0.02
  extent: [0.0, 0.0, 7.6, 7.6]
  base: 0.0
patches:
  - {name: wall-south, rect: {min: [0.0, 0.0], max: [7.6, 0.2]}, height: 1.2}
  - {name: wall-north, rect: {min: [0.0, 7.4], max: [7.6, 7.6]}, height: 1.2}
  - {name: wall-west, rect: {min: [0.0, 0.0], max: [0.2, 7.6]}, height: 1.2}
  - {name: wall-east, rect: {min: [7.4, 0.0], max: [7.6, 7.6]}, height: 1.2}
  # the corridor, x in [3.6, 5.0], from the north wall to y = 3.8 (west) / 5.0 (east)
  - {name: corridor-west, rect: {min: [3.4, 3.8], max: [3.6, 7.4]}, height: 1.2}
  - {name: corridor-east, rect: {min: [5.0, 5.0], max: [5.2, 7.4]}, height: 1.2}
  # the room east of the corridor, closed to the south
  - {name: dead-end-wall, rect: {min: [5.2, 4.8], max: [7.4, 5.0]}, height: 1.2}
  - {name: corridor-crate-1, rect: {min: [4.7, 5.2], max: [5.0, 5.5]}, height: 0.6}
  - {name: corridor-crate-2, rect: {min: [4.4, 4.6], max: [4.7, 4.9]}, height: 0.6}
  - {name: corridor-crate-3, rect: {min: [5.2, 4.5], max: [5.5, 4.8]}, height: 0.6}
  # the room west of the corridor and the staircase, closed off by a stub from the west
  # rail and a wall down to the south wall
  - {name: stub-wall, rect: {min: [2.4, 2.8], max: [3.8, 3.0]}, height: 1.2}
  - {name: lower-wall, rect: {min: [2.4, 0.2], max: [2.6, 3.0]}, height: 1.2}
  # the staircase, running south from y = 4.4 between two rails
  - name: stairs-up
    stairs: {start: [5.0, 4.4], yaw: -1.5707963, width: 2.4, tread: 0.6, rise: 0.08, steps: 2, from: 0.0}
  - name: stairs-down
    stairs: {start: [5.0, 3.2], yaw: -1.5707963, width: 2.4, tread: 0.6, rise: -0.08, steps: 1, from: 0.16}
  - {name: rail-west, rect: {min: [3.6, 2.6], max: [3.8, 4.4]}, height: 0.8}
  - {name: rail-east, rect: {min: [6.2, 2.6], max: [6.4, 4.4]}, height: 0.8}
  # crates on the treads, leaving a lane of about 1.2 m
  - {name: stairs-crate-1, rect: {min: [3.9, 3.3], max: [4.2, 3.6]}, height: 0.7}
  - {name: stairs-crate-2, rect: {min: [5.6, 3.9], max: [5.9, 4.2]}, height: 0.7}
  - {name: stairs-crate-3, rect: {min: [5.7, 2.7], max: [6.0, 3.0]}, height: 0.7}
  # crates closing the way round the staircase on the east
  - {name: east-crate-1, rect: {min: [6.4, 3.2], max: [6.9, 3.7]}, height: 0.6}
  - {name: east-crate-2, rect: {min: [6.9, 3.2], max: [7.4, 3.7]}, height: 0.6}
  - {name: goal-crate-1, rect: {min: [4.6, 0.3], max: [4.9, 0.6]}, height: 0.6}
  - {name: goal-crate-2, rect: {min: [5.0, 0.9], max: [5.3, 1.2]}, height: 0.6}
start:
  left: [4.425, 6.9, -1.5707963]
  right: [4.175, 6.9, -1.5707963]
  support: right
goal: {center: [3.4, 1.0], radius: 0.5}
planner: {criterion: steps, budget: 10.0, seed: 0}
expect:
  plan: {criterion: steps, iterations: 20000, seeds: [0, 1, 2], success_rate: 1.0, max_cost: 70}
  simulate: {reaches_goal: true, falls: false}
