"""Planner presets: ``paper`` runs the paper's RRT* exactly, whatever the robot file says."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from stairkit.cli.pipeline import prepare_world
from stairkit.errors import WorldError
from stairkit.planner import PlanOptions, plan_world
from stairkit.planner.offline.presets import apply_preset
from stairkit.planner.offline.rrtstar import run_rrtstar, search_inputs
from stairkit.world import load_world
from stairkit.world.planner_keys import PAPER_PRESET
from tests.planner.maps import PARAMS, flat, problem, with_band

ROOT = Path(__file__).resolve().parents[2]
SPACIOUS = ROOT / "worlds" / "spacious.yaml"


def _paper_by_hand():
    """The paper's sampling and selection written out without the preset code."""
    return dataclasses.replace(PARAMS, goal_bias=0.0, retire_after=0, sampling="extent",
                               body_ahead=0.0, body_behind=0.0,  # R3's B, the cylinder
                               extra={**PARAMS.extra, "field_bias": 0.0, "adjust_shift": 0.0,
                                      "keep_subtrees": False,  # footnote 8's removals
                                      "goal_margin": 0.0})  # the disc itself


def _keys(params) -> dict[str, object]:
    """The preset's keys as ``params`` has them (fields or extra)."""
    return {k: getattr(params, k) if hasattr(params, k) else params.extra[k]
            for k in PAPER_PRESET}


def _tree_bits(tree) -> tuple[bytes, ...]:
    n = tree.n
    return (tree.swg[:n].tobytes(), tree.sup[:n].tobytes(), tree.parent[:n].tobytes(),
            tree.cost[:n].tobytes(), tree.apex[:n].tobytes(), tree.alive[:n].tobytes())


def test_paper_preset_grows_the_tree_of_the_papers_sampling_bit_for_bit() -> None:
    heights = with_band(flat(3.0, 2.0), 1.4, 1.6, 0.1)
    # The robot file refines the sampling (goal bias, retirement, field guidance) and the
    # expansion (footstep adjustment): the paper preset undoes it.
    assert PARAMS.goal_bias > 0 and PARAMS.retire_after > 0
    assert PARAMS.extra["field_bias"] > 0 and PARAMS.extra["adjust_shift"] > 0
    paper = apply_preset(PARAMS, "paper")
    by_hand = _paper_by_hand()
    assert _keys(paper) == _keys(by_hand)
    pa = problem(heights, (2.6, 1.0), extra=_keys(paper))
    pb = problem(heights, (2.6, 1.0), extra=_keys(by_hand))
    assert (pa.search.goal_bias, pa.search.retire_after) == (0.0, 0.0)
    assert all(np.array_equal(a, b) for a, b in zip(pa.search, pb.search, strict=True))
    assert pa.sample_cells.size == 0
    terrain, search = search_inputs(pa)
    assert terrain.guide.order.size == 0 and terrain.footable.size == 0  # no field, no adjust
    assert search.field_bias == 0.0 and search.adjust.shape == (0, 3)
    first = run_rrtstar(pa, iterations=1500, seed=3)
    second = run_rrtstar(pb, iterations=1500, seed=3)
    assert _tree_bits(first.tree) == _tree_bits(second.tree)
    default = run_rrtstar(problem(heights, (2.6, 1.0)), iterations=1500, seed=3)
    assert _tree_bits(default.tree) != _tree_bits(first.tree)  # the refinements change the tree


def test_paper_preset_overrides_the_world_and_is_recorded(tmp_path) -> None:
    doc = yaml.safe_load(SPACIOUS.read_text())
    doc["planner"] = {"goal_bias": 0.3, "retire_after": 4, "iterations": 400, "seed": 2}
    path = tmp_path / "spacious.yaml"
    path.write_text(yaml.safe_dump(doc))
    prepared = prepare_world(path)
    paper = plan_world(prepared.world, prepared.robot, prepared.emap, prepared.clearance,
                       PlanOptions(preset="paper"))
    doc["planner"] = {"preset": "paper", "iterations": 400, "seed": 2}
    path.write_text(yaml.safe_dump(doc))
    again = prepare_world(path)
    world_paper = plan_world(again.world, again.robot, again.emap, again.clearance)
    assert _tree_bits(paper.search_tree) == _tree_bits(world_paper.search_tree)
    if world_paper.plan is not None:
        assert world_paper.plan.planner["preset"] == "paper"
    default = plan_world(again.world, again.robot, again.emap, again.clearance,
                         PlanOptions(preset="default"))
    assert _tree_bits(default.search_tree) != _tree_bits(paper.search_tree)


def test_preset_conflicting_with_a_paper_key_is_an_input_error(tmp_path) -> None:
    doc = yaml.safe_load(SPACIOUS.read_text())
    doc["planner"] = {"preset": "paper", "goal_bias": 0.1}
    path = tmp_path / "clash.yaml"
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(WorldError, match="planner.goal_bias.*preset: paper"):
        load_world(path)
    doc["planner"] = {"preset": "fast"}
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(WorldError, match="preset"):
        load_world(path)
    assert set(PAPER_PRESET) >= {"goal_bias", "retire_after", "sampling", "field_bias",
                                 "adjust_shift"}


def test_cli_preset_option_writes_the_preset_into_footsteps_json(tmp_path) -> None:
    out = tmp_path / "out"
    run = subprocess.run([sys.executable, "-m", "stairkit", "plan", str(SPACIOUS), "--iterations",
                          "3000", "--preset", "paper", "-o", str(out)],
                         capture_output=True, text=True, cwd=ROOT)
    assert run.returncode in (0, 3), run.stderr
    if run.returncode == 0:
        doc = json.loads((out / "footsteps.json").read_text())
        assert doc["planner"]["preset"] == "paper"
    bad = subprocess.run([sys.executable, "-m", "stairkit", "plan", str(SPACIOUS), "--preset",
                          "fast"], capture_output=True, text=True, cwd=ROOT)
    assert bad.returncode == 2 and "preset" in bad.stderr
