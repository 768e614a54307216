stairkit: 1
name: stones_arc_lattice_gap
description: A user's arc of 0.44 m stepping stones (yaws 0.2-0.9 rad, heights 0, 0.05, 0.10 m, gaps about 0.05 m), the goal on the third stone; the dense lattice holds no plan, RRT* finds 11 steps (tests/planner/test_lattice_proof.py).
map: {resolution: 0.02, extent: [0.0, 0.0, 5.0, 4.0], base: hole}
patches:
  - {name: start_pad, height: 0.0, rect: {min: [0.0, 0.0], max: [1.2, 1.4]}}
  - {name: s1, height: 0.05, rect: {center: [1.45, 0.70], size: [0.44, 0.44], yaw: 0.2}}
  - {name: s2, height: 0.10, rect: {center: [1.93, 0.82], size: [0.44, 0.44], yaw: 0.3}}
  - {name: s3, height: 0.05, rect: {center: [2.38, 1.02], size: [0.44, 0.44], yaw: 0.5}}
  - {name: s4, height: 0.0, rect: {center: [2.78, 1.30], size: [0.44, 0.44], yaw: 0.7}}
  - {name: s5, height: 0.05, rect: {center: [3.10, 1.66], size: [0.44, 0.44], yaw: 0.9}}
  - {name: end_pad, height: 0.05, rect: {min: [3.0, 2.0], max: [4.6, 3.6]}}
start: {left: [0.5, 0.8, 0.0], right: [0.5, 0.6, 0.0], support: right}
planner: {optimal_lattice: dense}
goal: {center: [2.38, 1.02], radius: 0.15}
