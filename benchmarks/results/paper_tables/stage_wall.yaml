# Stage 4 of campaigns/paper_tables.yaml: the wall-time rows of both presets, a few runs per row (this 2-core machine)
# (same run identities, so paper_tables.yaml skips them afterwards). Run on 2026-12-24 with
# runs: 2 (03:26-04:08 UTC), then runs: 3 (04:08-04:29 UTC): the third run of every row.
campaign: 1
name: paper-tables
description: Tables 1-3, paper and default presets, wall-time budgets (1, 5, 10, 25 s)
worlds: [../../../worlds/rod.yaml, ../../../worlds/ditch.yaml, ../../../worlds/corridor.yaml, ../../../worlds/maze.yaml, ../../../worlds/spacious.yaml]
criteria: [steps, height, clearance]
planners: [rrtstar]
presets: [paper, default]
budgets:
  - {seconds: 1}
  - {seconds: 5}
  - {seconds: 10}
  - {seconds: 25}
runs: 3
