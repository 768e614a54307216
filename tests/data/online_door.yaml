stairkit: 1
name: online_door
description: >
  On-line test world of the §4.5 fallback: the robot starts in a walled closet open to
  the east (+x), most of it within the exogenous knowledge around the feet (0.6 m). At
  t = 0.5 s a door closes the opening: the tree then has neither goal nor frontier
  vertices, the robot walks the still valid part of its plan, stops and searches standing
  still. At t = 8 s the door opens again; the search finds a subgoal beyond it and the
  robot walks on to the goal.
map:
  resolution: 0.02
  extent: [-0.6, -0.9, 3.0, 0.9]
  base: 0.0
patches:
  - {name: wall-north, rect: {min: [-0.5, 0.45], max: [0.85, 0.65]}, height: 1.0}
  - {name: wall-south, rect: {min: [-0.5, -0.65], max: [0.85, -0.45]}, height: 1.0}
  - {name: wall-west, rect: {min: [-0.5, -0.65], max: [-0.3, 0.65]}, height: 1.0}
start:
  left: [0.0, 0.125, 0.0]
  right: [0.0, -0.125, 0.0]
  support: right
goal: {center: [2.4, 0.0], radius: 0.4}
planner: {criterion: steps, budget: 1.0, seed: 0}
events:
  - {at: 0.5, add: {name: door, rect: {min: [0.65, -0.45], max: [0.85, 0.45]}, height: 1.0}}
  - {at: 8.0, remove: door}
expect:
  simulate: {online: true, reaches_goal: true, falls: false}
