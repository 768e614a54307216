stairkit: 1
name: event_on_start
description: >
  Off-line physics test world: flat ground; at t = 6.0 s, when the robot has walked
  0.8 m (tests/sim/test_events.py's straight plan), a 0.3 m crate appears on the start
  stance's right foot. The event's scene keeps the robot's start stance on the first
  terrain (it is only the scene's key frame: the walk carries the state over).
map:
  resolution: 0.02
  extent: [-0.5, -0.8, 2.5, 0.8]
  base: 0.0
patches: []
start:
  left: [0.0, 0.125, 0.0]
  right: [0.0, -0.125, 0.0]
  support: right
goal: {center: [1.8, 0.0], radius: 0.4}
planner: {criterion: steps, budget: 1.0, seed: 0}
events:
  - {at: 6.0, add: {name: crate, rect: {min: [-0.2, -0.4], max: [0.16, -0.06]}, height: 0.3}}
