# A small world with every shape: a floor, a yawed block, a polygon platform, a round
# pillar, a hole, and a staircase up to a landing.
stairkit: 1
name: small
description: every shape on a 4 m x 3 m map
map:
  resolution: 0.02
  extent: [0.0, 0.0, 4.0, 3.0]
  base: hole
patches:
  - name: floor
    height: 0.0
    rect: {min: [0.0, 0.0], max: [4.0, 3.0]}
  - name: block
    height: 0.10
    rect: {center: [1.0, 2.3], size: [0.6, 0.4], yaw: 0.5}
  - name: platform
    height: 0.05
    polygon: [[2.6, 2.2], [3.6, 2.2], [3.6, 2.9], [3.1, 2.6], [2.6, 2.9]]
  - name: pillar
    height: 1.0
    circle: {center: [0.5, 0.6], radius: 0.15}
  - name: pit
    height: hole
    rect: {min: [1.8, 0.1], max: [2.2, 0.5]}
  - name: stairs-up
    stairs: {start: [1.2, 1.2], yaw: 0.0, width: 0.8, tread: 0.3, rise: 0.1, steps: 4, from: 0.0}
  - name: landing
    height: 0.4
    rect: {min: [2.4, 0.8], max: [3.4, 1.6]}
start:
  left: [0.4, 1.325, 0.0]
  right: [0.4, 1.075, 0.0]
  support: right
goal:
  center: [3.0, 1.2]
  radius: 0.3
robot: hrp4
planner:
  criterion: steps+0.5*clearance
  budget: 2.0
  seed: 3
events:
  - {at: 4.0, add: {name: crate, height: 0.2, rect: {center: [2.0, 2.0], size: [0.3, 0.3]}}}
  - {at: 2.0, move: block, by: [0.2, 0.0]}
  - {at: 6.0, remove: crate}
expect:
  plan:
    criterion: steps
    budget: 2.0
    seeds: [0, 1]
    success_rate: 1.0
    max_cost: 40
  simulate:
    reaches_goal: true
    falls: false
