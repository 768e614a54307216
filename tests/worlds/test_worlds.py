"""The bundled worlds: they load, build, and have the structure the paper describes."""

from __future__ import annotations

import contextlib
import io
from pathlib import Path

import numpy as np
import pytest

from stairkit.cli.main import main
from stairkit.export.build_files import BUILD_FILES
from stairkit.maps import rasterize
from stairkit.robot import load_robot
from stairkit.world import load_world

REPO = Path(__file__).resolve().parents[2]
PAPER_WORLDS = ("rod", "ditch", "corridor", "maze", "spacious")
ALL_WORLDS = sorted((REPO / "worlds").glob("*.yaml"))
OBSTACLE = 0.5  # [m]: every bundled world's walls and crates stand at least this high


@pytest.fixture(scope="module")
def robot():
    return load_robot("hrp4")


def world_and_heights(name: str):
    world = load_world(REPO / "worlds" / f"{name}.yaml")
    return world, np.asarray(rasterize(world).heights, dtype=np.float64)


def cell_of(world, x: float, y: float) -> tuple[int, int]:
    r = world.map.resolution
    return (int((y - world.map.extent[1]) // r), int((x - world.map.extent[0]) // r))


def reachable(heights: np.ndarray, start: tuple[int, int], dz: float) -> np.ndarray:
    """Cells connected to ``start`` by 4-neighbour moves changing height by at most dz."""
    finite = np.isfinite(heights)
    ok_x = finite[:, 1:] & finite[:, :-1] & (np.abs(np.diff(heights, axis=1)) <= dz + 1e-9)
    ok_y = finite[1:, :] & finite[:-1, :] & (np.abs(np.diff(heights, axis=0)) <= dz + 1e-9)
    reach = np.zeros(heights.shape, dtype=bool)
    reach[start] = True
    while True:
        grown = reach.copy()
        grown[:, 1:] |= reach[:, :-1] & ok_x
        grown[:, :-1] |= reach[:, 1:] & ok_x
        grown[1:, :] |= reach[:-1, :] & ok_y
        grown[:-1, :] |= reach[1:, :] & ok_y
        if np.array_equal(grown, reach):
            return reach
        reach = grown


def goal_reachable(world, heights: np.ndarray, dz: float) -> bool:
    reach = reachable(heights, cell_of(world, *world.start.support_pose[:2]), dz)
    return bool(reach[cell_of(world, *world.goal.center)])


def patch_mask(world, name: str) -> np.ndarray:
    patch = next(p for p in world.patches if p.name == name)
    r, (x0, y0, _, _) = world.map.resolution, world.map.extent
    xs = x0 + (np.arange(world.map.nx) + 0.5) * r
    ys = y0 + (np.arange(world.map.ny) + 0.5) * r
    marker = np.zeros((world.map.ny, world.map.nx))
    patch.paint(xs[None, :], ys[:, None], marker)
    return marker != 0


def test_the_five_paper_worlds_are_bundled() -> None:
    assert {p.stem for p in ALL_WORLDS} >= set(PAPER_WORLDS)


@pytest.mark.parametrize("path", ALL_WORLDS, ids=[p.stem for p in ALL_WORLDS])
def test_world_loads_and_builds(path: Path, tmp_path) -> None:
    world = load_world(path)
    assert world.name == path.stem and world.description
    assert world.expect.plan is not None and world.expect.simulate is not None
    assert world.expect.simulate.reaches_goal is True and world.expect.simulate.falls is False
    with contextlib.redirect_stdout(io.StringIO()):
        assert main(["build", str(path), "-o", str(tmp_path)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(BUILD_FILES)


@pytest.mark.parametrize("name", PAPER_WORLDS)
def test_steps_goal_and_obstacles_follow_section_3_2_4(name: str, robot) -> None:
    world, heights = world_and_heights(name)
    assert world.goal.radius == 0.5
    rise = 0.10 if name == "ditch" else 0.08
    surface = np.isfinite(heights)
    if name == "rod":  # the rod is a thin obstacle to step over, not a step
        surface &= ~patch_mask(world, "rod")
    levels = np.unique(heights[surface])
    walkable = levels[levels < OBSTACLE]
    np.testing.assert_allclose(np.diff(walkable), rise, atol=1e-6)
    obstacles = levels[levels >= OBSTACLE]
    assert obstacles.size > 0
    # an obstacle is out of reach of a step (R2) and of the swing apex, and blocks the body
    bounds = robot.planner
    assert obstacles.min() - walkable.max() > max(bounds.dz_plus, bounds.h_max)
    assert obstacles.min() > walkable.max() + bounds.z_b
    assert goal_reachable(world, heights, bounds.dz_plus)


def test_rod_is_too_thin_to_step_on_but_can_be_stepped_over(robot) -> None:
    world, heights = world_and_heights("rod")
    rod = patch_mask(world, "rod")
    width = rod.any(axis=0).sum() * world.map.resolution
    assert 0 < width < robot.foot_size[1]
    assert np.all(heights[rod] == pytest.approx(0.05)) and 0.05 < robot.planner.h_max
    # the rod spans the platform: the goal is beyond it on every line
    assert rod.all(axis=0).any()


def test_ditch_can_only_be_entered_from_the_left(robot) -> None:
    world, heights = world_and_heights("ditch")
    dz = robot.planner.dz_plus
    middle_cells = patch_mask(world, "ditch-middle") & (heights < OBSTACLE)
    middle = heights[middle_cells].max()
    assert middle < -dz  # more than a step below both platforms at z = 0
    closed = heights.copy()
    closed[patch_mask(world, "ditch-upper")] = middle  # no way in from the left
    assert not goal_reachable(world, closed, dz)
    closed = heights.copy()
    closed[patch_mask(world, "ditch-lower")] = middle  # no way out to the right
    assert not goal_reachable(world, closed, dz)


def test_corridor_is_left_only_through_its_open_end(robot) -> None:
    world, heights = world_and_heights("corridor")
    dz = robot.planner.dz_plus
    assert goal_reachable(world, heights, dz)
    # a wall across the corridor (x in [3.6, 5.0], between its two walls) seals the start in
    closed = heights.copy()
    r, x0, y0 = world.map.resolution, world.map.extent[0], world.map.extent[1]
    iy0, iy1 = int((5.6 - y0) / r), int((5.8 - y0) / r)
    closed[iy0:iy1, int((3.6 - x0) / r):int((5.0 - x0) / r)] = 1.2
    assert not goal_reachable(world, closed, dz)


def test_maze_has_two_routes(robot) -> None:
    world, heights = world_and_heights("maze")
    dz = robot.planner.dz_plus
    west = patch_mask(world, "west-stairs-up")
    east = patch_mask(world, "east-stairs-up")
    for blocked in (west, east):
        one_route = heights.copy()
        one_route[blocked] = 1.2
        assert goal_reachable(world, one_route, dz)
    none = heights.copy()
    none[west | east] = 1.2
    assert not goal_reachable(world, none, dz)


def test_spacious_goal_is_reachable_round_the_staircase(robot) -> None:
    world, heights = world_and_heights("spacious")
    dz = robot.planner.dz_plus
    stairs = patch_mask(world, "stairs-up") | patch_mask(world, "stairs-down")
    flat = heights.copy()
    flat[stairs] = 1.2
    assert goal_reachable(world, flat, dz)
    # the straight line from the start to the goal crosses the staircase
    (sx, sy), (gx, gy) = world.start.support_pose[:2], world.goal.center
    line = [cell_of(world, sx + t * (gx - sx), sy + t * (gy - sy)) for t in np.linspace(0, 1, 200)]
    assert any(stairs[c] for c in line)
