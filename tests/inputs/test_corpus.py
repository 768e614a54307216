"""Every file of the corpus of bad inputs is refused: exit 2, one line naming it, no output.

One test per corpus file (tests/inputs/generate.py writes them; each file's name says
what is wrong with it). Commands run in-process through :func:`stairkit.cli.main.main`.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from stairkit.cli.main import main
from stairkit.errors import DataFileError
from stairkit.export.gait_files import read_gait_npz
from stairkit.maps import ElevationMap
from tests.inputs.corpus import HERE, command_for, corpus_files, reader_for

FILES = corpus_files()


def test_the_corpus_covers_every_reader() -> None:
    kinds = {p.parent.name for p in FILES}
    assert kinds == {"footsteps", "worlds", "robots", "urdf", "npz", "cli"}
    assert len(FILES) >= 100


@pytest.mark.parametrize("path", FILES, ids=[str(p.relative_to(HERE)) for p in FILES])
def test_bad_input_is_refused_cleanly(path: Path, tmp_path: Path, capsys) -> None:
    reader = reader_for(path)
    if reader is not None:
        with pytest.raises(DataFileError) as info:
            if reader == "gait":
                read_gait_npz(path)
            else:
                ElevationMap.load_npz(path)
        assert info.value.exit_code == 2 and str(path) in str(info.value)
        return
    args = command_for(path, tmp_path)
    try:
        code = main(args)
    except SystemExit as exc:  # argparse usage errors
        code = int(exc.code or 0)
    err = capsys.readouterr().err
    assert code == 2, err
    assert "Traceback" not in err and err.strip(), err
    lines = err.strip().splitlines()
    assert all(line.startswith("stairkit ") for line in lines), err
    assert len(lines) <= 3, err
    out = tmp_path / "out"
    assert not out.exists() or not any(out.iterdir()), sorted(out.iterdir())
