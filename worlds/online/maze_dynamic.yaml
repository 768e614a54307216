stairkit: 1
name: maze_dynamic
description: >
  Paper Fig. 16, the dynamic Maze walked on-line (§4): obstacles are moved during the
  walk. When the robot leaves its starting room (its soles' midpoint within 0.5 m of the
  room's opening; the paper: t = 14 s) a crate is put across the western way round the
  long wall (the shorter route, the one taken first), forcing the eastern one; when it
  comes within 2.2 m of the goal's centre (the paper: t = 70 s) another is put on the
  way to the goal from the east, in front of it. The events follow the robot's progress,
  not the clock, so that they land on its way whatever its pace. The scene is worlds/maze.yaml (paper
  Fig. 7, "Maze"): a walled square room. The robot leaves its starting room in the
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
  # the western way round the long wall (x 0.2 to 1.2 at the wall's end) is closed as the
  # robot leaves its room (the opening: x 2.2 to 3.6 at y = 6.6)
  - when: {near: [2.9, 6.5], radius: 0.5}
    add: {name: block-west, rect: {min: [0.2, 5.4], max: [1.2, 6.0]}, height: 0.6}
  # an obstacle in front of the goal, on the way from the eastern staircase, once the robot
  # is near (armed after the first event)
  - when: {near: [3.6, 0.6], radius: 2.2}
    add: {name: block-goal, rect: {min: [3.7, 1.0], max: [4.3, 1.4]}, height: 0.6}
expect:
  # the paper: 106 steps (Fig. 16). Physics, seed 0, 1500 iterations per invocation
  # (deterministic): 100 steps on main 6f48b96; goal reached with no fall.
  simulate: {online: true, mode: physics, iterations: 1500, reaches_goal: true, falls: false,
             landings_valid: true, steps: [1, 130]}
