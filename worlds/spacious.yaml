stairkit: 1
name: spacious
description: >
  Paper Fig. 7, "Spacious": a wide walled room. The goal lies straight ahead of the
  robot beyond a staircase of three treads with side rails (8 cm steps: up two, down one,
  then down to the floor) across most of its width; it can be reached either over the staircase (fewest steps, Fig.
  9 left) or round it on flat ground (least height variation, Fig. 9 middle). A wall runs
  along the robot's left flank at the start; crates
  stand around as obstacles.
map:
  resolution: 0.02
  extent: [0.0, 0.0, 6.0, 8.4]
  base: 0.0
patches:
  - {name: wall-south, rect: {min: [0.0, 0.0], max: [6.0, 0.2]}, height: 1.2}
  - {name: wall-north, rect: {min: [0.0, 8.2], max: [6.0, 8.4]}, height: 1.2}
  - {name: wall-west, rect: {min: [0.0, 0.0], max: [0.2, 8.4]}, height: 1.2}
  - {name: wall-east, rect: {min: [5.8, 0.0], max: [6.0, 8.4]}, height: 1.2}
  # the wall on the robot's left flank, turning east
  - {name: flank-wall, rect: {min: [3.5, 6.6], max: [3.7, 8.2]}, height: 1.2}
  - {name: flank-wall-east, rect: {min: [3.5, 6.4], max: [5.2, 6.6]}, height: 1.2}
  # the staircase of Fig. 7, running south between two rails: three deep treads, the middle
  # one highest (up 8 cm, up 8 cm, down 8 cm, then down to the floor), 3.2 m wide
  - name: stairs-up
    stairs: {start: [2.6, 4.8], yaw: -1.5707963, width: 3.2, tread: 0.7, rise: 0.08, steps: 2, from: 0.0}
  - name: stairs-down
    stairs: {start: [2.6, 3.4], yaw: -1.5707963, width: 3.2, tread: 0.7, rise: -0.08, steps: 1, from: 0.16}
  - {name: rail-west, rect: {min: [0.8, 2.7], max: [1.0, 4.8]}, height: 0.8}
  - {name: rail-east, rect: {min: [4.2, 2.7], max: [4.4, 4.8]}, height: 0.8}
  - {name: crate-flank-1, rect: {min: [3.7, 5.9], max: [4.0, 6.2]}, height: 0.6}
  - {name: crate-flank-2, rect: {min: [4.2, 5.7], max: [4.5, 6.0]}, height: 0.6}
  - {name: crate-north-1, rect: {min: [0.6, 7.4], max: [0.9, 7.7]}, height: 0.6}
  - {name: crate-north-2, rect: {min: [1.1, 7.1], max: [1.4, 7.4]}, height: 0.6}
  - {name: crate-east, rect: {min: [5.45, 3.6], max: [5.75, 3.9]}, height: 0.6}
  - {name: crate-south-1, rect: {min: [4.7, 0.3], max: [5.0, 0.6]}, height: 0.6}
  - {name: crate-south-2, rect: {min: [5.1, 0.7], max: [5.4, 1.0]}, height: 0.6}
start:
  left: [3.125, 7.4, -1.5707963]
  right: [2.875, 7.4, -1.5707963]
  support: right
goal: {center: [2.6, 1.8], radius: 0.5}
planner: {criterion: steps, budget: 5.0, seed: 0}
expect:
  plan: {criterion: steps, iterations: 20000, seeds: [0, 1, 2], success_rate: 1.0, max_cost: 50}
  simulate: {reaches_goal: true, falls: false}
