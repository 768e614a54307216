# The paper's Tables 1-3 (RRT*, 100 runs per row), in both comparisons of docs/results.md:
# iteration-matched budgets (each row gets the paper's mean iteration count of that row:
# comparable across machines) first, then the paper's wall-time budgets (1, 5, 10, 25 s:
# comparable only on the paper's i7-8700K). Runs execute in the order of the budgets, then
# of the presets: an interrupted campaign has its first rows complete. Table 4 (weighted A*)
# is campaigns/paper_table4.yaml; run it into the same folder to report all four tables:
#
#   python -m stairkit campaign run campaigns/paper_tables.yaml -o build/paper_tables
#   python -m stairkit campaign run campaigns/paper_table4.yaml -o build/paper_tables
#   python -m stairkit campaign report build/paper_tables
campaign: 1
name: paper-tables
description: Tables 1-3 of the paper, iteration-matched and wall-time budgets, paper preset and default
worlds: [../worlds/rod.yaml, ../worlds/ditch.yaml, ../worlds/corridor.yaml, ../worlds/maze.yaml,
         ../worlds/spacious.yaml]
criteria: [steps, height, clearance]
planners: [rrtstar]
presets: [paper, default]
budgets:
  - {paper_iterations: 1}
  - {paper_iterations: 5}
  - {paper_iterations: 10}
  - {paper_iterations: 25}
  - {seconds: 1}
  - {seconds: 5}
  - {seconds: 10}
  - {seconds: 25}
runs: 100
