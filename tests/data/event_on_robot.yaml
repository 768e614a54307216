stairkit: 1
name: event_on_robot
description: >
  Off-line physics test world: flat ground; at t = 3.0 s a 0.3 m crate appears where the
  right foot stands then (x = 0.4 m in tests/sim/test_events.py's straight plan): a world
  event scheduled without regard to the robot. The walk holds the event back until the
  right foot has left the crate's place.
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
  - {at: 3.0, add: {name: crate, rect: {min: [0.25, -0.4], max: [0.56, -0.06]}, height: 0.3}}
