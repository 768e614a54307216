# Stage 3 of campaigns/paper_tables.yaml: the default preset's iteration-matched rows
# (same run identities, so paper_tables.yaml skips them afterwards).
campaign: 1
name: paper-tables
description: Tables 1-3, default preset, iteration-matched budgets
worlds: [../../../worlds/rod.yaml, ../../../worlds/ditch.yaml, ../../../worlds/corridor.yaml, ../../../worlds/maze.yaml, ../../../worlds/spacious.yaml]
criteria: [steps, height, clearance]
planners: [rrtstar]
presets: [default]
budgets:
  - {paper_iterations: 1}
  - {paper_iterations: 5}
  - {paper_iterations: 10}
  - {paper_iterations: 25}
runs: 100
