"""The R2 reachability field: sound for every R1/R2-feasible step, strong enough for trenches."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stairkit.planner.kernels.grid_cells import wrap_angle
from stairkit.planner.kernels.r2_field import (
    build_r2_reach,
    goal_cells,
    reach_search,
    reach_search_reference,
)
from stairkit.planner.kernels.r2_footing import (
    footing_box,
    footing_box_reference,
    hop_ok,
    hop_ok_reference,
)
from stairkit.planner.kernels.r2_steps import uniform_bins
from stairkit.planner.kernels.r2_tables import r2_geometry
from stairkit.planner.kernels.requirements import (
    r1_footstep_ok_reference,
    r2_stance_ok_reference,
)
from stairkit.planner.kernels.yaw_bins import bin_of_reference
from stairkit.planner.offline.explain import r2_proof, widest_crossing
from tests.planner.maps import (
    BOUNDS,
    FOOT,
    HALF_LENGTH,
    HALF_WIDTH,
    PARAMS,
    RES,
    flat,
    with_band,
)

ROOT = Path(__file__).resolve().parents[2]
GEO = r2_geometry(RES, HALF_LENGTH, HALF_WIDTH, BOUNDS)
BINS = uniform_bins()
FULL = 0 | (3 << 4) | 0 | (3 << 12)


def _rough_map(seed: int) -> np.ndarray:
    """A 2.4 x 2.0 m floor with random holes and raised blocks (0.02 m cells)."""
    rng = np.random.default_rng(seed)
    heights = flat(2.4, 2.0)
    for _ in range(6):
        x, y = rng.uniform(0.2, 2.0), rng.uniform(0.2, 1.6)
        w, d = rng.uniform(0.04, 0.4), rng.uniform(0.04, 0.4)
        z = [-np.inf, 0.08, 0.15, 0.3][int(rng.integers(4))]
        heights = with_band(heights, x, x + w, z, y, y + d)
    return heights


def _cell(x: float, y: float) -> tuple[int, int]:
    return math.floor(y / RES), math.floor(x / RES)


def _sub(x: float, y: float) -> tuple[int, int]:
    iy, ix = _cell(x, y)
    return (min(int((y / RES - iy) * GEO.m), GEO.m - 1),
            min(int((x / RES - ix) * GEO.m), GEO.m - 1))


def _box_holds(code: int, si: int, sj: int) -> bool:
    return (code & 15) <= si <= (code >> 4) & 15 and (code >> 8) & 15 <= sj <= (code >> 12) & 15


def _r1(heights: np.ndarray, x: float, y: float, yaw: float) -> bool:
    iy, ix = _cell(x, y)
    if not (0 <= iy < heights.shape[0] and 0 <= ix < heights.shape[1]):
        return False
    return r1_footstep_ok_reference(heights, 0.0, 0.0, RES, x, y, float(heights[iy, ix]), yaw,
                                    HALF_LENGTH, HALF_WIDTH)


@settings(max_examples=300, deadline=None)
@given(seed=st.integers(0, 5), x=st.floats(0.1, 2.3), y=st.floats(0.1, 1.9),
       yaw=st.floats(-math.pi, math.pi))
def test_every_footstep_r1_accepts_lies_in_the_footing_box_of_its_bin(seed, x, y, yaw) -> None:
    heights = _rough_map(seed)
    if not _r1(heights, x, y, yaw):
        return
    iy, ix = _cell(x, y)
    b = bin_of_reference(BINS, yaw)
    code = footing_box_reference(heights, iy, ix, b, GEO)
    assert code >= 0 and _box_holds(code, *_sub(x, y)), (x, y, yaw, b, code)
    assert footing_box(heights.astype(np.float64), iy, ix, b, GEO) == code


@settings(max_examples=400, deadline=None)
@given(seed=st.integers(0, 5), x=st.floats(0.3, 2.1), y=st.floats(0.3, 1.7),
       yaw=st.floats(-math.pi, math.pi), fx=st.floats(0.0, 1.0), fy=st.floats(0.0, 1.0),
       ft=st.floats(0.0, 1.0), left=st.booleans())
def test_every_r1_r2_step_is_a_hop_of_the_field(seed, x, y, yaw, fx, fy, ft, left) -> None:
    """A step R1 and R2 accept joins the footing boxes of its bins by a hop (both tests)."""
    heights = _rough_map(seed) if seed else flat(2.4, 2.0)
    dxm, dxp, dym, dyp, _, _, dtm, dtp, ell = BOUNDS
    lx = -dxm + fx * (dxm + dxp)
    lat = ell - dym + fy * (dym + dyp)
    turn = -dtm + ft * (dtm + dtp)
    prev_foot = 1 if left else 0  # the new footstep is the other foot
    ly = lat if prev_foot == 1 else -lat
    dth = turn if prev_foot == 1 else -turn
    c, s = math.cos(yaw), math.sin(yaw)
    nx_, ny_ = x + c * lx - s * ly, y + s * lx + c * ly
    nyaw = float(wrap_angle(yaw + dth))
    if not (_r1(heights, x, y, yaw) and _r1(heights, nx_, ny_, nyaw)):
        return
    a, cc = _cell(x, y), _cell(nx_, ny_)
    prev = np.array([x, y, heights[a], yaw])
    new = np.array([nx_, ny_, heights[cc], nyaw])
    if not r2_stance_ok_reference(prev_foot, prev, new, BOUNDS):
        return
    b, bc = bin_of_reference(BINS, yaw), bin_of_reference(BINS, nyaw)
    assert bc in GEO.img[GEO.img_start[b]:GEO.img_start[b + 1]].tolist()
    offset = [cc[0] - a[0], cc[1] - a[1]]
    assert offset in GEO.off[GEO.off_start[b]:GEO.off_start[b + 1]].tolist()
    row = GEO.all_off.tolist().index(offset)
    assert b in GEO.hold[GEO.hold_start[row]:GEO.hold_start[row + 1]].tolist()
    code_a = footing_box_reference(heights, *a, b, GEO)
    code_c = footing_box_reference(heights, *cc, bc, GEO)
    for ca, ccode in ((code_a, code_c), (FULL, FULL), (code_a, FULL)):
        assert hop_ok_reference(GEO, a, ca, cc, ccode, b), (x, y, yaw, lx, ly, dth)
        assert hop_ok(GEO, a[0], a[1], ca, cc[0], cc[1], ccode, b)


def test_search_and_twin_reach_the_same_cells() -> None:
    # the numpy search expands cells in batches: the same closure when it ends by itself,
    # the same verdict on the goal; a capped search stops (neither proves anything)
    for n_points, m in ((6, 2), (64, 4)):
        geo = r2_geometry(RES, HALF_LENGTH, HALF_WIDTH, BOUNDS, n_points=n_points, m=m)
        for seed in range(3):
            heights = _rough_map(seed)[:40, :50].astype(np.float64)
            goal = goal_cells(heights.shape, (0.0, 0.0), RES, (0.9, 0.6), 0.1)
            prio = np.zeros(heights.shape, dtype=np.int64)
            for g in (goal, np.zeros_like(goal)):
                got = reach_search(heights, geo, g, 20, 10, prio, 0.16 + 1e-6, 0.16 + 1e-6,
                                   10 ** 6)
                want = reach_search_reference(heights, geo, g, 20, 10, prio, 0.16 + 1e-6,
                                              0.16 + 1e-6, 10 ** 6)
                assert got[1:3] == want[1:3], (n_points, seed)
                if not want[1]:
                    assert np.array_equal(got[0], want[0]) and got[3] == want[3]
            capped = reach_search(heights, geo, np.zeros_like(goal), 20, 10, prio,
                                  0.16 + 1e-6, 0.16 + 1e-6, 30)
            assert capped[1:3] == (False, False) and capped[3] == 30


def test_footing_codes_are_the_kernel_twins_boxes() -> None:
    from stairkit.planner.kernels.r2_batch import footing_codes

    heights = _rough_map(4)[:40, :50].astype(np.float64)
    ny, nx = heights.shape
    rows = []
    for iy in range(8, 32, 3):
        for ix in range(8, 42, 3):
            sig = [0 <= iy + di < ny and 0 <= ix + dj < nx
                   and abs(float(heights[iy + di, ix + dj]) - float(heights[iy, ix])) <= 1e-6
                   for di, dj in GEO.hull.tolist()]
            rows.append(((iy, ix), np.packbits(np.array(sig))))
    codes = footing_codes(GEO, np.stack([r[1] for r in rows]))
    for (cell, _), got in zip(rows, codes):
        if not np.isfinite(heights[cell]):
            continue
        want = [footing_box_reference(heights, *cell, b, GEO) for b in range(0, 128, 5)]
        assert got[::5].tolist() == want, cell


def test_plan_footsteps_lie_in_the_reachable_cells() -> None:
    from stairkit.planner.offline.rrtstar import run_rrtstar
    from tests.planner.maps import problem

    heights = with_band(with_band(flat(3.0, 2.0), 1.2, 1.3, -np.inf), 2.0, 3.0, 0.15)
    pb = problem(heights, (2.5, 1.0))
    found = run_rrtstar(pb, iterations=3000, seed=0)
    assert found.success
    far = (100.0, 100.0)  # no goal: the whole reachable set
    reach = build_r2_reach(pb.heights, pb.origin, RES, pb.half_footprint, pb.r2_bounds,
                           (0.4, 0.875), far, 0.1)
    assert reach.complete and not reach.goal_hit
    for pose in found.poses[2:]:
        assert reach.reached[_cell(float(pose[0]), float(pose[1]))], pose


def test_a_trench_wider_than_the_widest_crossing_is_proved_a_narrower_one_is_not() -> None:
    # widest straight trench one R2 step crosses: 0.191 m (docs/worlds.md, "Trenches")
    assert widest_crossing(BOUNDS, (HALF_LENGTH, HALF_WIDTH)) == pytest.approx(0.191, abs=2e-3)
    for width, proved in ((0.18, False), (0.24, True)):
        heights = with_band(flat(4.0, 3.0), 1.9, 1.9 + width, -np.inf)
        reach = build_r2_reach(heights, (0.0, 0.0), RES, (HALF_LENGTH, HALF_WIDTH), BOUNDS,
                               (0.8, 1.375), (3.2, 1.5), 0.3)
        assert reach.proved == proved, width


def _world_problem(path: Path):
    from stairkit.cli.pipeline import prepare_world
    from stairkit.planner.api import _pose3, world_params
    from stairkit.planner.problem import build_problem

    prepared = prepare_world(path)
    world = prepared.world
    params = world_params(prepared.robot.planner, world.planner.extra if world.planner else {})
    swing = "right" if world.start.support == "left" else "left"
    emap = prepared.emap
    return build_problem(emap.heights, emap.origin, emap.resolution,
                         prepared.clearance.clearance, _pose3(emap, getattr(world.start, swing)),
                         _pose3(emap, getattr(world.start, world.start.support)),
                         world.start.support, tuple(world.goal.center), world.goal.radius,
                         params, prepared.robot.foot_size)


WORLDS = (sorted((ROOT / "worlds" / "hard").glob("*.yaml"))
          + sorted((ROOT / "worlds").glob("*.yaml")))


@pytest.mark.parametrize("path", WORLDS, ids=[p.stem for p in WORLDS])
def test_the_field_proves_the_unsolvable_worlds_and_no_other(path: Path) -> None:
    reach = r2_proof(_world_problem(path))
    assert reach.complete
    assert reach.proved == path.stem.endswith("_unsolvable"), path.stem


def test_tables_read_back_from_the_kernel_cache_equal_the_built_ones(tmp_path, monkeypatch) -> None:
    """``stairkit plan``'s proof reads the tables from the keyed cache folder: the same
    arrays, dtypes and numbers as those it would build."""
    from stairkit import kernel_cache
    from stairkit.planner.kernels import r2_tables

    monkeypatch.setattr(kernel_cache, "_FOLDER", [tmp_path])
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    args = (RES, HALF_LENGTH, HALF_WIDTH, tuple(float(v) for v in BOUNDS), 64, 4)
    built = r2_tables._build(*args)
    r2_tables._geometry.cache_clear()
    try:
        written = r2_tables._geometry(*args)
        assert len(list((tmp_path / "r2_tables").glob("*.npz"))) == 1
        r2_tables._geometry.cache_clear()
        read = r2_tables._geometry(*args)
    finally:
        r2_tables._geometry.cache_clear()
    for name in r2_tables.R2Geometry._fields:
        a, b, c = getattr(built, name), getattr(written, name), getattr(read, name)
        assert type(a) is type(c) and np.array_equal(a, c) and np.array_equal(a, b), name
        if isinstance(a, np.ndarray):
            assert a.dtype == c.dtype and c.flags.c_contiguous and c.flags.writeable, name


def test_the_proof_is_computed_once_per_map_start_and_goal() -> None:
    """The plan command asks before building the clearance map, the planner again after."""
    from dataclasses import replace

    from stairkit.planner.problem import build_problem

    heights = with_band(flat(2.4, 1.2), 1.0, 1.4, -np.inf)
    problem = build_problem(heights, (0.0, 0.0), RES, None, (0.4, 0.5, 0.0, 0.0),
                            (0.4, 0.7, 0.0, 0.0), "left", (2.0, 0.6), 0.1, PARAMS, FOOT,
                            "steps")
    first = r2_proof(problem)
    assert r2_proof(replace(problem, clearance=np.zeros_like(problem.clearance))) is first
    moved = replace(problem, goal_center=(2.0, 0.5))
    assert r2_proof(moved) is not first and r2_proof(moved).proved == first.proved
