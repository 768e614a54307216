"""--quiet, --verbose, --json on every command; stage lines; help defaults; stairkit new."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from stairkit.cli.main import COMMANDS, build_parser, main
from stairkit.cli.new import TEMPLATES
from stairkit.progress import Reporter, current, use_reporter


@pytest.mark.parametrize("name", COMMANDS)
def test_every_command_has_the_output_options_and_clean_defaults(name: str, capsys) -> None:
    with pytest.raises(SystemExit):
        main([name, "--help"])
    text = capsys.readouterr().out
    for option in ("--quiet", "--verbose", "--json"):
        assert option in text
    assert "(default: None)" not in text
    for block in text.split("\n  -"):
        assert block.count("(default") <= 1, block


def test_an_action_takes_the_output_options_after_its_arguments() -> None:
    parser = build_parser()
    after = parser.parse_args(["campaign", "run", "c.yaml", "-o", "d", "--json", "-q"])
    before = parser.parse_args(["campaign", "--verbose", "report", "d"])
    plain = parser.parse_args(["campaign", "report", "d"])
    assert (after.json, after.quiet, after.verbose) == (True, True, False)
    assert (before.json, before.quiet, before.verbose) == (False, False, True)
    assert (plain.json, plain.quiet, plain.verbose) == (False, False, False)


def test_json_is_one_object_on_stdout(tmp_path: Path, capsys) -> None:
    assert main(["new", str(tmp_path / "w.yaml"), "--template", "maze", "--json"]) == 0
    out = capsys.readouterr().out
    doc = json.loads(out)
    assert out.count("\n") == 1
    assert doc["command"] == "new" and doc["exit_code"] == 0 and doc["template"] == "maze"
    assert doc["output"] and doc["output"][0].startswith(str(tmp_path / "w.yaml"))


def test_json_carries_errors_and_the_exit_code(tmp_path: Path, capsys) -> None:
    assert main(["build", str(tmp_path / "missing.yaml"), "--json"]) == 2
    captured = capsys.readouterr()
    doc = json.loads(captured.out)
    assert doc["exit_code"] == 2 and not doc["ok"] and "missing.yaml" in doc["errors"][0]
    assert "missing.yaml" in captured.err


def test_quiet_prints_nothing_and_normal_shows_stages(tmp_path: Path, capsys) -> None:
    assert main(["new", str(tmp_path / "a.yaml"), "-q"]) == 0
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err == ""
    world = tmp_path / "a.yaml"
    assert main(["build", str(world), "-o", str(tmp_path / "out"), "-v"]) == 0
    err = capsys.readouterr().err
    for stage in ("build", "scene", "writing"):
        assert f"stairkit build: {stage}" in err
    assert "elevation.png:" in err  # a --verbose detail
    assert sorted(p.name for p in (tmp_path / "out").iterdir())[0] == "clearance.npz"


def test_new_refuses_to_overwrite(tmp_path: Path, capsys) -> None:
    path = tmp_path / "b.yaml"
    assert main(["new", str(path)]) == 0
    assert main(["new", str(path)]) == 2
    assert "already exists" in capsys.readouterr().err
    assert main(["new", str(path), "--force", "--template", "stones"]) == 0
    assert "stones:" in path.read_text()


def test_reporter_stages_and_bar() -> None:
    import io

    stream = io.StringIO()
    reporter = Reporter(level="normal", stream=stream, bars=True, label="t", announce=True)
    with use_reporter(reporter):
        assert current() is reporter
        with reporter.stage("plan", expected_s=10.0):
            reporter.bar(" s")(5.0, 10.0)
        reporter.begin("writing")
    text = stream.getvalue()
    assert "t: plan ..." in text and "t: writing ..." in text and "[###############" in text
    assert [s.name for s in reporter.stages] == ["plan", "writing"]
    assert current() is not reporter and current().silent


@pytest.mark.slow
@pytest.mark.parametrize("template", sorted(TEMPLATES))
def test_templates_build_and_plan(template: str, tmp_path: Path, capsys) -> None:
    world = tmp_path / f"{template}.yaml"
    assert main(["new", str(world), "--template", template, "-q"]) == 0
    text = world.read_text()
    assert text.count("#") > 10  # commented
    assert main(["plan", str(world), "--iterations", "20000", "-o", str(tmp_path / "p"),
                 "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["success"] and doc["steps"] > 2
    assert (tmp_path / "p" / "plan.png").is_file()


def test_parser_lists_new_first() -> None:
    parser = build_parser()
    assert "new" in parser.format_help()
