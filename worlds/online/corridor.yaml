stairkit: 1
name: corridor_online
description: >
  Paper Fig. 15, the Corridor walked on-line (§4): the robot knows only the ground around
  its feet, maps with its head camera and replans at every step with a budget of one step
  (T_ss + T_ds). The scene is worlds/corridor.yaml (paper Fig. 7, "Corridor"): a walled square room. The robot starts inside a corridor,
  facing its closed end; it must turn back, leave the corridor by its open end, walk
  down the left side, then ascend and descend a staircase (8 cm steps) among crates to
  reach the goal. The room right of the corridor is a dead end.
map:
  resolution: 0.02
  extent: [0.0, 0.0, 5.6, 5.6]
  base: 0.0
patches:
  - {name: wall-south, rect: {min: [0.0, 0.0], max: [5.6, 0.2]}, height: 1.2}
  - {name: wall-north, rect: {min: [0.0, 5.4], max: [5.6, 5.6]}, height: 1.2}
  - {name: wall-west, rect: {min: [0.0, 0.0], max: [0.2, 5.6]}, height: 1.2}
  - {name: wall-east, rect: {min: [5.4, 0.0], max: [5.6, 5.6]}, height: 1.2}
  # the corridor: x in [2.4, 3.4], closed at its south end, open towards the north wall
  - {name: corridor-west, rect: {min: [2.2, 2.6], max: [2.4, 4.6]}, height: 1.2}
  - {name: corridor-east, rect: {min: [3.4, 2.6], max: [3.6, 4.6]}, height: 1.2}
  - {name: corridor-end, rect: {min: [2.2, 2.6], max: [3.6, 2.8]}, height: 1.2}
  - {name: dead-end-wall, rect: {min: [3.6, 2.6], max: [5.4, 2.8]}, height: 1.2}
  - {name: corridor-crate-1, rect: {min: [2.4, 2.8], max: [2.7, 3.1]}, height: 0.6}
  - {name: corridor-crate-2, rect: {min: [3.1, 2.8], max: [3.4, 3.1]}, height: 0.6}
  # the staircase across the southern band: up two treads, down two
  - name: stairs-up
    stairs: {start: [2.0, 1.4], yaw: 0.0, width: 2.4, tread: 0.4, rise: 0.08, steps: 2, from: 0.0}
  - name: stairs-down
    stairs: {start: [2.8, 1.4], yaw: 0.0, width: 2.4, tread: 0.4, rise: -0.08, steps: 1, from: 0.16}
  - {name: stairs-crate-1, rect: {min: [2.1, 0.3], max: [2.4, 0.6]}, height: 0.7}
  - {name: stairs-crate-2, rect: {min: [2.9, 2.1], max: [3.2, 2.4]}, height: 0.7}
  - {name: stairs-crate-3, rect: {min: [1.0, 1.9], max: [1.3, 2.2]}, height: 0.6}
  - {name: goal-crate-1, rect: {min: [4.4, 0.2], max: [4.7, 0.5]}, height: 0.6}
  - {name: goal-crate-2, rect: {min: [5.1, 1.8], max: [5.4, 2.1]}, height: 0.6}
start:
  left: [3.025, 3.6, -1.5707963]
  right: [2.775, 3.6, -1.5707963]
  support: right
goal: {center: [4.6, 1.2], radius: 0.5}
planner: {criterion: steps, budget: 1.0, seed: 0}
expect:
  # the paper: 54 steps on-line (Fig. 15). Physics, seed 0, 1500 iterations per invocation
  # (deterministic): 90 steps on main 6f48b96 (issue 10 item 3's 1.3 x the optimum is not
  # met: docs/online.md, "Not done"); the bound catches a regression, not the goal.
  simulate: {online: true, mode: physics, iterations: 1500, reaches_goal: true, falls: false,
             landings_valid: true, steps: [1, 110]}
