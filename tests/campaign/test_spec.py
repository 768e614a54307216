"""Campaign files: strict loading (FILE:LINE errors, exit 2), grid expansion, paper rows."""

from __future__ import annotations

from pathlib import Path

import pytest

from stairkit.campaign import CampaignError, expand, load_campaign, parse_campaign
from stairkit.campaign.grid import WorldInfo
from stairkit.campaign.paper import paper_iterations, paper_rows
from stairkit.cli.main import main

DATA = Path(__file__).resolve().parents[1] / "data"

GOOD = f"""\
campaign: 1
name: tiny
worlds: [{DATA / 'flat_small.yaml'}, {DATA / 'stairs_small.yaml'}]
criteria: [steps, height]
presets: [paper, default]
budgets: [{{iterations: 100}}, {{seconds: 0.5}}]
runs: 3
"""


def _infos(campaign) -> dict[Path, WorldInfo]:
    return {p: WorldInfo(str(p), p.stem if p.stem != "flat_small" else "rod", "w" + p.stem,
                         "r") for p in campaign.worlds}


def test_grid_is_the_product_of_the_axes_times_the_seeds() -> None:
    campaign = parse_campaign(GOOD)
    runs = expand(campaign, _infos(campaign))
    assert len(runs) == 2 * 2 * 2 * 2 * 3
    assert len({r.config_hash for r in runs}) == len(runs)
    # budgets first, then presets: an interrupted campaign has its first rows complete
    assert [r.budget_kind for r in runs[:24]] == ["iterations"] * 24
    assert [r.preset for r in runs[:12]] == ["paper"] * 12
    first = runs[0]
    assert first.max_iterations == 100 and first.budget_s is None
    seconds = [r for r in runs if r.budget_kind == "seconds"]
    assert all(r.budget_s == 0.5 and r.max_iterations is None for r in seconds)


def test_config_hash_follows_the_world_bytes() -> None:
    campaign = parse_campaign(GOOD)
    infos = _infos(campaign)
    before = expand(campaign, infos)[0].config_hash
    path = campaign.worlds[0]
    infos[path] = WorldInfo(str(path), infos[path].name, "changed", "r")
    assert expand(campaign, infos)[0].config_hash != before


def test_paper_iterations_are_the_paper_rows_means() -> None:
    assert len([r for r in paper_rows() if r.planner == "rrtstar"]) == 60
    assert paper_iterations("rrtstar", "steps", "ditch", 5) == 18632
    assert paper_iterations("astar", "steps", "rod", 100) == 650
    with pytest.raises(CampaignError, match="no row"):
        paper_iterations("rrtstar", "steps", "ditch", 7)


@pytest.mark.parametrize(("text", "line", "needle"), [
    ("campaign: 2\n", 1, "format version 1"),
    ("campaign: 1\nname: Bad Name\n", 2, "identifier"),
    ("campaign: 1\nname: x\nworlds: [nowhere.yaml]\nbudgets: [{seconds: 1}]\nruns: 1\n", 3,
     "existing world file"),
    (f"campaign: 1\nname: x\nworlds: [{DATA / 'flat_small.yaml'}]\n"
     "budgets:\n  - {seconds: 1}\n  - {iterations: 2.5}\nruns: 1\n", 6, "positive integer"),
    (f"campaign: 1\nname: x\nworlds: [{DATA / 'flat_small.yaml'}]\ncriteria: [steps, speed]\n"
     "budgets: [{seconds: 1}]\nruns: 1\n", 4, "one of steps, height, clearance"),
    (f"campaign: 1\nname: x\nworlds: [{DATA / 'flat_small.yaml'}]\nbudgets: [{{seconds: 1}}]\n"
     "runs: 1\nseeds: [1]\n", 5, "exactly one of"),
    (f"campaign: 1\nname: x\nworlds: [{DATA / 'flat_small.yaml'}]\nbudgets: [{{seconds: 1}}]\n"
     "runs: 1\nbudget: 3\n", 6, "unknown key 'budget'"),
    ("campaign: 1\nname: x\nname: y\n", 3, "each key once"),
])
def test_bad_files_name_the_line_and_exit_2(tmp_path: Path, capsys, text: str, line: int,
                                            needle: str) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(CampaignError) as info:
        load_campaign(path)
    assert f"{path}:{line}:" in str(info.value) and needle in str(info.value)
    assert main(["campaign", "run", str(path), "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert f"bad.yaml:{line}:" in err and "Traceback" not in err
    assert not (tmp_path / "out").exists()
