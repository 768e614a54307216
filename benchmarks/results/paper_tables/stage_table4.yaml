# The paper's Table 4: weighted A* (w = 5), minimizing the number of steps. A* is
# deterministic, so one run per row: with the paper's expansion count of each world
# (iteration-matched) and with its 100 s budget. (Stage of 2026-12-23: one budget.)
campaign: 1
name: paper-table4
worlds: [../../../worlds/rod.yaml, ../../../worlds/ditch.yaml, ../../../worlds/corridor.yaml, ../../../worlds/maze.yaml,
         ../../../worlds/spacious.yaml]
criteria: [steps]
planners: [astar]
presets: [default]
budgets:
  - {paper_iterations: 100}
runs: 1
