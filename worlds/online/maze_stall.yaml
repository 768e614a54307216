stairkit: 1
name: maze_stall
description: >
  Paper Fig. 17, the dynamic Maze in which the planner finds no subgoal (§4.5): when the
  robot has landed its second footstep (the paper: t = 3 s), while it walks out of its
  starting room, a door closes the room's opening; with the room mapped the tree has
  neither goal nor frontier vertices, so the robot keeps the valid part of its plan,
  reaches that subgoal and stops; standing, it searches without a step budget; the door
  opens again 9 s after it closed (the paper: t = 12 s), the search finds a subgoal
  beyond it and the walk resumes. The events follow the robot's progress, not the clock. The scene is worlds/maze.yaml (paper Fig. 7,
  "Maze"): a walled square room. The robot leaves its starting room in the
  north into an east-west passage closed to the south by a long wall; it can go round
  either end of that wall. Both routes then cross a staircase (8 cm steps: up two
  treads, down one, then down to the floor) on either side of a central wall and meet at
  the goal in the south. The western route (left in the top view, as in the paper's
  figure) is the shorter one. Crates stand along the routes as obstacles.
map:
  resolution: 0.02
  extent: [0.0, 0.0, 7.0, 9.4]
  base: 0.0
patches:
  - {name: wall-south, rect: {min: [0.0, 0.0], max: [7.0, 0.2]}, height: 1.2}
  - {name: wall-north, rect: {min: [0.0, 9.2], max: [7.0, 9.4]}, height: 1.2}
  - {name: wall-west, rect: {min: [0.0, 0.0], max: [0.2, 9.4]}, height: 1.2}
  - {name: wall-east, rect: {min: [6.8, 0.0], max: [7.0, 9.4]}, height: 1.2}
  # the starting room, open to the south
  - {name: room-west, rect: {min: [2.0, 6.6], max: [2.2, 9.2]}, height: 1.2}
  - {name: room-east, rect: {min: [3.6, 6.6], max: [3.8, 9.2]}, height: 1.2}
  # the long wall south of the passage: a wide way round in the west, a narrow one in the east
  - {name: long-wall, rect: {min: [1.2, 5.6], max: [6.2, 5.8]}, height: 1.2}
  - {name: centre-wall, rect: {min: [3.4, 1.8], max: [3.6, 5.6]}, height: 1.2}
  - name: west-stairs-up
    stairs: {start: [1.8, 4.6], yaw: -1.5707963, width: 3.2, tread: 0.4, rise: 0.08, steps: 2, from: 0.0}
  - name: west-stairs-down
    stairs: {start: [1.8, 3.8], yaw: -1.5707963, width: 3.2, tread: 0.4, rise: -0.08, steps: 1, from: 0.16}
  - name: east-stairs-up
    stairs: {start: [5.2, 4.6], yaw: -1.5707963, width: 3.2, tread: 0.4, rise: 0.08, steps: 2, from: 0.0}
  - name: east-stairs-down
    stairs: {start: [5.2, 3.8], yaw: -1.5707963, width: 3.2, tread: 0.4, rise: -0.08, steps: 1, from: 0.16}
  - {name: crate-room, rect: {min: [3.3, 8.6], max: [3.6, 8.9]}, height: 0.6}
  - {name: crate-passage-west, rect: {min: [0.3, 6.3], max: [0.6, 6.6]}, height: 0.6}
  - {name: crate-passage-east, rect: {min: [6.4, 6.6], max: [6.7, 6.9]}, height: 0.6}
  - {name: crate-west-stairs, rect: {min: [0.3, 3.9], max: [0.6, 4.2]}, height: 0.7}
  - {name: crate-east-stairs, rect: {min: [6.4, 3.9], max: [6.7, 4.2]}, height: 0.7}
  - {name: crate-centre-1, rect: {min: [3.3, 1.4], max: [3.7, 1.8]}, height: 0.6}
  - {name: crate-centre-2, rect: {min: [2.9, 1.6], max: [3.2, 1.9]}, height: 0.6}
  - {name: crate-goal-west, rect: {min: [1.2, 0.3], max: [1.5, 0.6]}, height: 0.6}
  - {name: crate-goal-east, rect: {min: [5.6, 0.4], max: [5.9, 0.7]}, height: 0.6}
start:
  left: [3.025, 8.8, -1.5707963]
  right: [2.775, 8.8, -1.5707963]
  support: right
goal: {center: [3.6, 0.6], radius: 0.5}
planner: {criterion: steps, budget: 1.0, seed: 0}
events:
  - {when: {steps: 2}, add: {name: door, rect: {min: [2.2, 6.4], max: [3.6, 6.6]}, height: 1.2}}
  - {when: {after: 9.0}, remove: door}
expect:
  # the paper: 103 steps (Fig. 17). Physics, seed 0, 1500 iterations per invocation
  # (deterministic): 115 steps on main 6f48b96.
  # the stall (§4.5 fallback) itself is checked by tests/sim/test_online.py
  simulate: {online: true, mode: physics, iterations: 1500, reaches_goal: true, falls: false,
             landings_valid: true, steps: [1, 140]}
