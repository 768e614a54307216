"""The generate: section: layouts expanded into patches, errors at the generator's keys."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stairkit.errors import WorldError
from stairkit.world import parse_world
from stairkit.world.schema import paint_patches

HEAD = """\
stairkit: 1
name: gen
map: {resolution: 0.02, extent: [0.0, 0.0, 8.0, 8.0], base: hole}
patches:
  - {name: floor, height: 0.0, rect: {min: [0.0, 0.0], max: [8.0, 8.0]}}
start: {left: [0.5, 1.125, 0.0], right: [0.5, 0.875, 0.0], support: right}
goal: {center: [7.0, 7.0], radius: 0.4}
generate:
"""


def world(body: str):
    return parse_world(HEAD + body, source="gen.yaml")


def height(w, x: float, y: float) -> float:
    return float(paint_patches(w.patches, w.map.base, np.array(x), np.array(y)))


def errors(body: str) -> list[str]:
    with pytest.raises(WorldError) as info:
        world(body)
    return str(info.value).splitlines()


STAIRS = """\
  - stairs:
      name: s
      start: [1.0, 1.0]
      yaw: 0.0
      width: 1.0
      tread: 0.5
      rise: 0.1
      flights: [2, 3]
      landing: 1.0
"""


def test_straight_flights_climb_through_a_landing() -> None:
    w = world(STAIRS + "      layout: straight\n")
    names = [p.name for p in w.patches]
    assert names == ["floor", "s-flight1", "s-landing1", "s-flight2"]
    assert height(w, 1.25, 1.0) == pytest.approx(0.1)     # tread 1
    assert height(w, 1.75, 1.0) == pytest.approx(0.2)     # tread 2
    assert height(w, 2.5, 1.0) == pytest.approx(0.2)      # landing x 2..3
    assert height(w, 3.25, 1.0) == pytest.approx(0.3)     # flight 2, tread 1
    assert height(w, 4.25, 1.0) == pytest.approx(0.5)     # its last tread
    assert height(w, 4.75, 1.0) == 0.0                    # beyond: floor
    assert height(w, 2.5, 1.6) == 0.0                     # beside the landing: floor


def test_l_turns_left_and_negative_turn_turns_right() -> None:
    w = world(STAIRS + "      layout: L\n")
    # Landing x 2..3, y 0.5..1.5; the second flight runs +y from y = 1.5 above x 2..3.
    assert height(w, 2.5, 1.0) == pytest.approx(0.2)
    assert height(w, 2.5, 1.75) == pytest.approx(0.3)
    assert height(w, 2.5, 2.75) == pytest.approx(0.5)
    assert height(w, 3.5, 1.0) == 0.0
    right = world(STAIRS.replace("start: [1.0, 1.0]", "start: [1.0, 5.0]")
                  + f"      turn: {-math.pi / 2}\n")
    assert height(right, 2.5, 4.25) == pytest.approx(0.3)
    assert height(right, 2.5, 5.75) == 0.0


def test_u_runs_back_beside_the_first_flight() -> None:
    w = world(STAIRS + "      layout: U\n      gap: 0.2\n")
    # Flight 2 starts at y = 1 + 1.2 and runs back toward -x over x 2..0.5.
    assert height(w, 2.5, 1.6) == pytest.approx(0.2)      # landing spans both flights
    assert height(w, 1.75, 2.2) == pytest.approx(0.3)
    assert height(w, 0.75, 2.2) == pytest.approx(0.5)
    assert height(w, 1.25, 1.0) == pytest.approx(0.1)     # first flight untouched


def test_stone_field_is_seeded_and_bounded() -> None:
    body = """\
  - stones:
      min: [2.0, 2.0]
      max: [4.0, 3.0]
      size: 0.3
      gap: 0.1
      height: 0.2
      jitter: 0.05
      seed: 7
"""
    a, b = world(body), world(body)
    stones = [p for p in a.patches if p.name and p.name.startswith("stones0-") and
              p.name != "stones0-ground"]
    assert len(stones) == 5 * 2  # floor((2 + 0.1) / 0.4) x floor((1 + 0.1) / 0.4)
    assert [p.height for p in stones] == [p.height for p in b.patches[2:]]
    heights = np.array([p.height for p in stones])
    assert np.all(np.abs(heights - 0.2) <= 0.05 + 1e-3) and np.ptp(heights) > 0
    assert height(a, 2.05, 2.05) == -math.inf             # the ground is a hole
    other = world(body.replace("seed: 7", "seed: 8"))
    assert [p.height for p in other.patches[2:]] != [p.height for p in stones]


def test_grid_copies_a_patch() -> None:
    w = world("""\
  - grid:
      patch: {name: crate, height: 0.3, rect: {center: [1.0, 1.0], size: [0.2, 0.2]}}
      count: [3, 2]
      spacing: [1.0, 2.0]
      at: [1.0, 1.0]
""")
    crates = [p for p in w.patches if p.name and p.name.startswith("crate-")]
    assert len(crates) == 6
    assert height(w, 2.0, 2.0) == pytest.approx(0.3)
    assert height(w, 4.0, 4.0) == pytest.approx(0.3)
    assert height(w, 5.0, 2.0) == 0.0


def test_errors_point_at_the_generator_keys() -> None:
    lines = errors(STAIRS + "      turn: 2.0\n")
    assert len(lines) == 1 and lines[0].startswith("gen.yaml:18: generate[0].stairs.turn:")
    lines = errors(STAIRS.replace("flights: [2, 3]", "flights: [2, 0]"))
    assert lines[0].startswith("gen.yaml:16: generate[0].stairs.flights[1]:")
    lines = errors(STAIRS.replace("      tread: 0.5\n", "      treads: 0.5\n"))
    assert any("generate[0].stairs.treads: unknown key; did you mean 'tread'?" in e
               for e in lines)
    lines = errors("  - {stones: {min: [1, 1], max: [2, 2], size: 0.3, gap: 0.1, height: 0},"
                   " grid: {}}\n")
    assert "expected exactly one generator" in lines[0] and lines[0].startswith("gen.yaml:9:")
    grid = ("  - {grid: {name: c, patch: {height: 1, circle: {center: [1, 1], radius: 0.1}},"
            " count: [1, 1], spacing: [1, 1]}}\n")
    lines = errors(grid * 2)
    assert lines[0].startswith("gen.yaml:10: generate[1].grid.name:")
    assert "'c-0-0' is already used on line 9" in lines[0]


def test_events_may_name_generated_patches() -> None:
    w = parse_world(HEAD + STAIRS + "events:\n  - {at: 1.0, remove: s-landing1}\n",
                    source="gen.yaml")
    assert [p.name for p in w.patches_at(2.0)] == ["floor", "s-flight1", "s-flight2"]
