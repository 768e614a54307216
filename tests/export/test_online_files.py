"""map_sequence.npz is read like every other npz file: strictly, the field named."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.errors import DataFileError
from stairkit.export.online_files import read_map_sequence


def _arrays(**changes: object) -> dict[str, object]:
    arrays: dict[str, object] = dict(
        time=np.array([0.0, 1.0]), heights=np.zeros((2, 3, 4), np.float32),
        plan=np.zeros((3, 4)), plan_start=np.array([0, 1, 3]),
        kind=np.array(["goal", "frontier"]), origin=np.zeros(2), resolution=np.array(0.02),
        goal=np.zeros(3), foot_size=np.array([0.25, 0.13]))
    arrays.update(changes)
    return arrays


def test_a_valid_sequence_splits_its_plans(tmp_path) -> None:
    np.savez(tmp_path / "m.npz", **_arrays())
    sequence = read_map_sequence(tmp_path / "m.npz")
    assert [len(p) for p in sequence.plans] == [1, 2] and sequence.kinds == ("goal", "frontier")


@pytest.mark.parametrize(("changes", "field"), [
    ({"plan_start": np.array([0, 5, 3])}, "plan_start"),
    ({"kind": np.array(["goal"])}, "kind"),
    ({"time": np.array([0.0, np.nan])}, "time"),
    ({"heights": np.zeros((2, 3), np.float32)}, "heights"),
])
def test_a_bad_field_is_named(tmp_path, changes, field) -> None:
    np.savez(tmp_path / "m.npz", **_arrays(**changes))
    with pytest.raises(DataFileError, match=field):
        read_map_sequence(tmp_path / "m.npz")


def test_a_file_that_is_no_archive_is_a_data_file_error(tmp_path) -> None:
    (tmp_path / "m.npz").write_bytes(b"junk")
    with pytest.raises(DataFileError, match="npz"):
        read_map_sequence(tmp_path / "m.npz")
