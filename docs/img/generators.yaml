stairkit: 1
name: generators
description: the generate example of docs/worlds.md (an L flight, a U flight, stones, a grid)
map:
  resolution: 0.02
  extent: [0.0, 0.0, 9.0, 6.0]
  base: 0.0
patches: []
generate:
  - stairs:
      name: l
      start: [0.6, 1.0]
      yaw: 0.0
      width: 1.0
      tread: 0.3
      rise: 0.1
      flights: [4, 4]
      landing: 1.0
      layout: L
  - stairs:
      name: u
      start: [3.6, 0.8]
      yaw: 0.0
      width: 0.8
      tread: 0.3
      rise: 0.1
      flights: [4, 4]
      landing: 0.8
      layout: U
      gap: 0.1
  - stones:
      name: s
      min: [6.2, 0.4]
      max: [8.8, 2.6]
      size: 0.4
      gap: 0.12
      stagger: true
      height: 0.1
      jitter: 0.04
      seed: 1
  - grid:
      name: crate
      patch: {height: 0.3, rect: {center: [4.0, 4.0], size: [0.4, 0.4]}}
      count: [4, 2]
      spacing: [1.0, 0.9]
start:
  left: [0.3, 3.625, 0.0]
  right: [0.3, 3.375, 0.0]
  support: right
goal: {center: [8.2, 4.6], radius: 0.4}
