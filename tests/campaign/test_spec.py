"""Campaign files: strict loading (FILE:LINE errors, exit 2), grid expansion, paper rows."""

from __future__ import annotations

from pathlib import Path

import pytest

from stairkit.campaign import CampaignError, expand, load_campaign, parse_campaign
from stairkit.campaign.grid import WorldInfo, robot_key, world_key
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
                         "r", key="k" + p.stem, robot_key="rk") for p in campaign.worlds}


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


def test_config_hash_follows_the_planning_keys_not_the_file_bytes() -> None:
    campaign = parse_campaign(GOOD)
    infos = _infos(campaign)
    before = expand(campaign, infos)[0].config_hash
    path = campaign.worlds[0]
    info = infos[path]
    infos[path] = WorldInfo(info.path, info.name, "other bytes", "other robot bytes",
                            key=info.key, robot_key=info.robot_key)
    assert expand(campaign, infos)[0].config_hash == before  # same world and robot planned
    for changed in ({"key": "changed"}, {"robot_key": "changed"}):
        infos[path] = WorldInfo(info.path, info.name, info.sha256, info.robot_sha256,
                                **{"key": info.key, "robot_key": info.robot_key, **changed})
        assert expand(campaign, infos)[0].config_hash != before


def test_world_key_ignores_expect_and_description_not_the_terrain(tmp_path: Path) -> None:
    from stairkit.world import load_world

    text = (DATA / "flat_small.yaml").read_text()
    variants = {
        "same": text,
        "expect": text.replace("max_cost: 15", "max_cost: 12"),
        "description": text.replace("Small test world", "A small world") + "# a comment\n",
        "goal": text.replace("center: [1.6, 0.0]", "center: [1.7, 0.0]"),
        "planner": text.replace("seed: 0}", "seed: 1}"),
    }
    keys = {}
    for name, body in variants.items():
        (tmp_path / f"{name}.yaml").write_text(body)
        keys[name] = world_key(load_world(tmp_path / f"{name}.yaml"))
    assert keys["expect"] == keys["same"] and keys["description"] == keys["same"]
    assert keys["goal"] != keys["same"] and keys["planner"] != keys["same"]


def test_robot_key_follows_the_planner_section_only(tmp_path: Path) -> None:
    import shutil

    from stairkit.resources import bundled_dir
    from stairkit.robot import load_robot

    source = bundled_dir("robots") / "hrp4"
    text = (source / "robot.yaml").read_text()
    keys = {}
    variants = {"same": text, "control": text.replace("kp: 5000.0", "kp: 4000.0", 1),
                "planner": text.replace("r_b: 0.25", "r_b: 0.26", 1)}
    for name, body in variants.items():
        assert name == "same" or body != text
        folder = tmp_path / name
        shutil.copytree(source, folder)
        (folder / "robot.yaml").write_text(body)
        keys[name] = robot_key(load_robot(folder))
    assert keys["control"] == keys["same"] != keys["planner"]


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
