import numpy as np
import pytest

from stairkit.errors import InputError
from stairkit.export.gait_files import GAIT_FORMAT, read_gait_npz, write_gait_npz
from stairkit.export.plot_gait import box_axis_extent, draw_gait
from stairkit.gait.gait import generate_gait
from tests.fixtures.gait_plans import turning_walk


@pytest.fixture(scope="module")
def gait(robot):
    return generate_gait(turning_walk(n_steps=3), robot)


def test_roundtrip_has_contract_arrays(tmp_path, gait):
    path = tmp_path / "gait.npz"
    write_gait_npz(path, gait)
    data = read_gait_npz(path)
    assert data["format"] == GAIT_FORMAT
    n = len(gait.time)
    for key in ("com", "com_vel", "zmp", "box_center"):
        np.testing.assert_array_equal(data[key], getattr(gait, key))
        assert data[key].shape == (n, 3)
    assert data["box_yaw"].shape == data["qp_solve_s"].shape == (n,)
    assert data["box_size"].shape == (3,) and data["eta"] == pytest.approx(3.6)
    assert data["contact"].shape == (n, 2) and data["contact"].all(axis=1)[0]
    single = data["phase_single"]
    assert single.any() and not data["contact"][single].all(axis=1).any()


def test_reader_rejects_other_files(tmp_path, gait):
    bad = tmp_path / "bad.npz"
    np.savez(bad, format=np.array("stairkit.replay/1"), time=np.zeros(3))
    with pytest.raises(InputError, match="format: expected 'stairkit.gait/1'"):
        read_gait_npz(bad)
    np.savez(bad, format=np.array(GAIT_FORMAT), time=np.zeros(3))
    with pytest.raises(InputError, match="missing arrays: eta"):
        read_gait_npz(bad)
    with pytest.raises(InputError, match="cannot read"):
        read_gait_npz(tmp_path / "none.npz")


def test_box_extent_and_picture(tmp_path, gait, robot):
    ext = box_axis_extent(np.array([0.0, np.pi / 2, np.pi / 4]), np.array([0.2, 0.1, 0.05]))
    np.testing.assert_allclose(ext[0], [0.1, 0.05, 0.025])
    np.testing.assert_allclose(ext[1], [0.05, 0.1, 0.025])
    np.testing.assert_allclose(ext[2, :2], [0.15 / np.sqrt(2)] * 2)
    png = tmp_path / "gait.png"
    draw_gait(png, gait, robot.foot_size, title="turn",
              measured={"time": gait.time, "com": gait.com + 0.001, "zmp": gait.zmp})
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000
