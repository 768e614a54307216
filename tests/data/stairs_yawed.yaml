stairkit: 1
name: stairs_yawed
description: >
  A user's flight at a non-axis yaw (online20): a plaza, four stairs up of 0.29 m treads and
  0.15 m rises turned 0.9 rad, a 1.0 m landing, four stairs down, a plaza with the goal;
  base hole, so the flight is the only way. For the long-step robot (robots/hrp4-long).
map: {resolution: 0.02, extent: [-0.4, -0.6, 5.0, 5.6], base: hole}
patches:
  - {name: plaza, height: 0.0, rect: {center: [0.765, 0.452], size: [1.4, 1.6], yaw: 0.9}}
  - name: up
    stairs: {start: [1.2, 1.0], yaw: 0.9, width: 1.2, tread: 0.29, rise: 0.15, steps: 4, from: 0.0}
  - {name: landing, height: 0.6, rect: {center: [2.232, 2.3], size: [1.0, 1.2], yaw: 0.9}}
  - name: down
    stairs: {start: [2.543, 2.692], yaw: 0.9, width: 1.2, tread: 0.29, rise: -0.15, steps: 4, from: 0.6}
  - {name: far-plaza, height: 0.0, rect: {center: [3.699, 4.149], size: [1.4, 1.6], yaw: 0.9}}
start: {left: [0.791, 0.686, 0.9], right: [0.987, 0.531, 0.9], support: right}
goal: {center: [3.637, 4.071], radius: 0.3}
robot: hrp4-long
