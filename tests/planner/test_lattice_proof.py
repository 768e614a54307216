"""A lattice that holds no plan does not tell the user that the world holds none.

The dense lattice's stance field on its 2 cm / 0.1 rad points can rule a goal out for the
lattice's poses only: on a user's arc of rotated stepping stones it finds no chain of
lattice steps onto the third stone, where RRT* (footsteps anywhere in R1's windows) plans
11 steps that ``stairkit check`` accepts. ``--planner optimal`` must then say that the
lattice holds no plan, not that the goal is unreachable from the start.
"""

from __future__ import annotations

from pathlib import Path

from stairkit.cli.main import main

DATA = Path(__file__).parent / "data"
WORLD = DATA / "stones_arc_lattice_gap.yaml"
PLAN = DATA / "stones_arc_lattice_gap.footsteps.json"


def test_a_checker_valid_plan_exists_on_the_stones_arc(capsys) -> None:
    assert main(["check", str(WORLD), str(PLAN)]) == 0
    assert "11 steps satisfy R1-R3" in capsys.readouterr().out


def test_the_dense_lattice_names_itself_when_it_holds_no_plan(tmp_path, capsys) -> None:
    code = main(["plan", str(WORLD), "--planner", "optimal", "--budget", "30",
                 "-o", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 3
    assert "the dense lattice (R2-dense steps on a 2 cm / 0.1 rad grid) holds no plan" in err
    assert "footsteps between the points are not ruled out" in err
    assert "unreachable from the start" not in err
    assert not (tmp_path / "out" / "footsteps.json").exists()
    assert (tmp_path / "out" / "plan.png").exists()
