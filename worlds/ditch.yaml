stairkit: 1
name: ditch
description: >
  Paper Fig. 7, "Ditch": a ditch between two platforms (10 cm steps). Its middle patch lies
  20 cm below both platforms, too low to step to directly; the robot must enter the ditch
  from the left by its upper patch (10 cm down), cross the middle patch, and leave by the
  lower patch on the right (two 10 cm steps up). Brick walls close the other two ways in
  and out; crates stand around as obstacles. The ditch column is 1.6 m wide, a third of
  the platform, as in Fig. 8.
map:
  resolution: 0.02
  extent: [-0.4, -0.4, 4.8, 3.6]
  base: 0.0
patches:
  # the ditch column, x in [1.6, 3.2]: upper (entry), middle (too low), lower (exit)
  - {name: ditch-upper, rect: {min: [1.6, 2.2], max: [3.2, 3.6]}, height: -0.1}
  - {name: ditch-middle, rect: {min: [1.6, 1.0], max: [3.2, 2.2]}, height: -0.2}
  - {name: ditch-lower, rect: {min: [1.6, -0.4], max: [3.2, 1.0]}, height: -0.1}
  # walls: the upper patch cannot be left to the right, the lower one not entered from the left
  - {name: wall-upper, rect: {min: [3.2, 2.0], max: [3.4, 3.6]}, height: 1.2}
  - {name: wall-lower, rect: {min: [1.4, -0.4], max: [1.6, 1.2]}, height: 1.2}
  - {name: crate-dark, rect: {min: [1.6, 1.9], max: [1.9, 2.2]}, height: 0.6}
  - {name: crate-start, rect: {min: [0.6, 3.1], max: [1.0, 3.5]}, height: 0.6}
  - {name: crate-low-1, rect: {min: [0.2, 0.4], max: [0.6, 0.8]}, height: 0.6}
  - {name: crate-low-2, rect: {min: [0.6, 0.2], max: [1.0, 0.6]}, height: 0.6}
  - {name: crate-low-3, rect: {min: [0.0, -0.2], max: [0.4, 0.2]}, height: 0.6}
  - {name: crate-right-1, rect: {min: [3.7, 2.9], max: [4.1, 3.3]}, height: 0.6}
  - {name: crate-right-2, rect: {min: [3.9, 2.4], max: [4.3, 2.8]}, height: 0.6}
  - {name: crate-right-3, rect: {min: [3.7, 1.9], max: [4.1, 2.3]}, height: 0.6}
start:
  # facing -y (towards the viewer of Fig. 7): the ditch lies to the robot's left
  left: [0.525, 2.8, -1.5707963]
  right: [0.275, 2.8, -1.5707963]
  support: right
goal: {center: [4.1, 0.5], radius: 0.5}
planner: {criterion: steps, budget: 5.0, seed: 0}
expect:
  plan: {criterion: steps, iterations: 40000, seeds: [0, 1, 2], success_rate: 1.0, max_cost: 45}
  simulate: {reaches_goal: true, falls: false}
