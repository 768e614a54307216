"""Loading valid worlds: every key lands in the frozen model with its defaults."""

from __future__ import annotations

import dataclasses
import hashlib
import math
from pathlib import Path

import pytest

from stairkit.errors import WorldError
from stairkit.world import (
    AddEvent,
    CircleShape,
    MoveEvent,
    PolygonShape,
    RectShape,
    RemoveEvent,
    StairsShape,
    load_world,
    parse_world,
)

from .malformed_cases import BASE

SMALL = Path(__file__).parent / "data" / "small.yaml"


def test_small_world_loads_every_section() -> None:
    world = load_world(SMALL)
    assert world.source == SMALL.resolve()
    assert world.sha256 == hashlib.sha256(SMALL.read_bytes()).hexdigest()
    assert world.name == "small" and world.description.startswith("every shape")
    assert (world.map.resolution, world.map.extent, world.map.base) == (
        0.02, (0.0, 0.0, 4.0, 3.0), -math.inf)
    assert (world.map.nx, world.map.ny, world.map.n_cells) == (200, 150, 30000)
    names = [p.name for p in world.patches]
    assert names == ["floor", "block", "platform", "pillar", "pit", "stairs-up", "landing"]
    floor, block, platform, pillar, pit, stairs, landing = world.patches
    assert floor.shape == RectShape((2.0, 1.5), (4.0, 3.0), 0.0)  # min/max normalised
    assert block.shape == RectShape((1.0, 2.3), (0.6, 0.4), 0.5)
    assert isinstance(platform.shape, PolygonShape) and len(platform.shape.vertices) == 5
    assert pillar.shape == CircleShape((0.5, 0.6), 0.15) and pillar.height == 1.0
    assert pit.height == -math.inf
    assert stairs.height is None and stairs.shape == StairsShape(
        (1.2, 1.2), 0.0, 0.8, 0.3, 0.1, 4, 0.0)
    assert landing.line == 28  # line of "- name: landing"
    assert world.start.left == (0.4, 1.325, 0.0) and world.start.support == "right"
    assert world.start.swing_foot == "left" and world.start.support_pose == world.start.right
    assert world.start.swing_pose == world.start.left
    assert world.goal.center == (3.0, 1.2) and world.goal.radius == 0.3
    assert world.goal.contains(3.0, 1.45) and not world.goal.contains(3.0, 1.55)
    assert world.robot == "hrp4"
    assert world.planner.criterion == "steps+0.5*clearance"
    assert (world.planner.budget, world.planner.seed) == (2.0, 3)
    assert world.expect is not None and world.expect.plan is not None
    assert world.expect.plan.seeds == (0, 1) and world.expect.plan.max_cost == 40.0
    assert world.expect.simulate is not None and world.expect.simulate.falls is False


def test_events_are_sorted_by_time_and_replayed() -> None:
    world = load_world(SMALL)
    assert [type(e) for e in world.events] == [MoveEvent, AddEvent, RemoveEvent]
    assert [e.at for e in world.events] == [2.0, 4.0, 6.0]
    assert [p.name for p in world.patches_at(1.9)] == [p.name for p in world.patches]
    moved = world.patches_at(2.0)[1]
    assert moved.name == "block" and isinstance(moved.shape, RectShape)
    assert moved.shape.center == pytest.approx((1.2, 2.3))
    assert world.patches_at(5.0)[-1].name == "crate"
    assert "crate" not in [p.name for p in world.patches_at(6.0)]


def test_progress_events_sort_last_in_file_order_and_apply_only_when_fired() -> None:
    from stairkit.world import Trigger

    text = SMALL.read_text(encoding="utf-8")
    world = load_world(SMALL)
    extra = ("  - {when: {near: [1.0, 2.0], radius: 0.5}, add: {name: late, rect: "
             "{min: [0.1, 0.1], max: [0.2, 0.2]}, height: 0.3}}\n"
             "  - {when: {after: 4.5}, remove: late}\n"
             "  - {at: 1.0, move: block, by: [0.0, 0.1]}\n")
    body = text.replace("events:\n", "events:\n" + extra, 1)
    assert body != text
    changed = parse_world(body)
    assert [e.at for e in changed.events][:4] == [1.0, 2.0, 4.0, 6.0]
    late = changed.events[-2:]
    assert [e.when for e in late] == [Trigger(near=(1.0, 2.0), radius=0.5), Trigger(after=4.5)]
    assert all(e.at == float("inf") for e in late)
    # by time, the progress events never count; after all events, both did
    assert "late" not in [p.name for p in changed.patches_at(1e4)]
    assert "late" in [p.name for p in changed.patches_after(len(changed.events) - 1)]
    assert "late" not in [p.name for p in changed.patches_after(len(changed.events))]
    assert len(world.events) == len(changed.events) - 3
    trigger = late[0].when
    assert trigger.met(0, (1.3, 2.3), 0.0, 0.0) and not trigger.met(9, (1.4, 2.4), 9.0, 0.0)
    steps, after = Trigger(steps=3), Trigger(after=4.5)
    assert steps.met(3, None, 0.0, 0.0) and not steps.met(2, None, 9.0, 0.0)
    assert after.met(0, None, 7.5, 3.0) and not after.met(0, None, 7.4, 3.0)


def test_defaults_of_optional_keys() -> None:
    text = BASE.replace("  resolution: 0.1\n", "").replace("  base: 0.0\n", "")
    text = text.replace("[0, 0, 4, 3]", "[0, 0, 4, 3.02]").replace("    height: 0.2\n",
                                                                   "    height: 0\n")
    text = text.replace("  base: 0.0", "")
    world = parse_world(text.replace("[0.5, 0.6, 0]", "[1.5, 1.6, 0]").replace(
        "[0.5, 0.4, 0]", "[1.5, 1.4, 0]"))
    assert world.map.resolution == 0.02 and world.map.base == -math.inf
    assert (world.map.nx, world.map.ny) == (200, 151)
    assert world.goal.radius == 0.5 and world.robot == "hrp4" and world.description == ""
    assert world.planner.criterion is None and world.planner.extra == {}
    assert world.events == () and world.expect is None and world.source is None
    assert world.sha256 == hashlib.sha256(text.replace("[0.5, 0.6, 0]", "[1.5, 1.6, 0]").replace(
        "[0.5, 0.4, 0]", "[1.5, 1.4, 0]").encode()).hexdigest()


def test_world_is_frozen() -> None:
    world = parse_world(BASE)
    with pytest.raises(dataclasses.FrozenInstanceError):
        world.name = "other"  # type: ignore[misc]


def test_extent_span_rounding_is_tolerated_but_half_cells_are_not() -> None:
    # 4.1 / 0.02 = 204.99999999999997 in floating point: a whole number of cells.
    world = parse_world(BASE.replace("resolution: 0.1", "resolution: 0.02").replace(
        "[0, 0, 4, 3]", "[-0.1, 0, 4.0, 3]"))
    assert world.map.nx == 205 and world.map.origin == (-0.1, 0.0)
    with pytest.raises(WorldError, match="whole number of cells"):
        parse_world(BASE.replace("resolution: 0.1", "resolution: 0.02").replace(
            "[0, 0, 4, 3]", "[0, 0, 4.01, 3]"))


def test_planner_overrides_and_robot_path() -> None:
    world = parse_world(BASE + "robot: ../robots/hrp4\nplanner:\n  criterion: 2*height + steps\n"
                        "  iterations: 500\n  k_gamma: 0.5\n  neighbourhood: relocation\n",
                        base_dir=Path("/tmp"))
    assert world.robot == "../robots/hrp4" and world.base_dir == Path("/tmp")
    assert world.planner.extra == {"iterations": 500, "k_gamma": 0.5,
                                   "neighbourhood": "relocation"}
    with pytest.raises(WorldError, match=r"planner\.neighbourhood: expected one of reach, "):
        parse_world(BASE + "planner:\n  neighbourhood: everywhere\n")


def test_start_feet_are_checked_at_their_cell_centre() -> None:
    # Cell centres lie at 0.05 + 0.1 k; the block's edges pass through cell centres at 1.05
    # and 1.95, which count as inside. A foot at x = 0.99 is in the cell centred at 0.95.
    text = BASE.replace("base: 0.0", "base: hole").replace(
        "{min: [1, 1], max: [2, 2]}", "{min: [1.05, 1.05], max: [1.95, 1.95]}")
    on_edge = text.replace("[0.5, 0.6, 0]", "[1.0, 1.6, 0]").replace("[0.5, 0.4, 0]",
                                                                   "[1.0, 1.4, 0]")
    assert parse_world(on_edge).start.left == (1.0, 1.6, 0.0)
    with pytest.raises(WorldError, match=r":12: start\.left: expected a foot on finite ground"):
        parse_world(on_edge.replace("[1.0, 1.6, 0]", "[0.99, 1.6, 0]"))
