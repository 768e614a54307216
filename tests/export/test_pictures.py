"""Pictures that read (issue 13 item 3): plan.png's colour height scale tells floor, steps,
walls and holes apart with tick labels that never overlap, gait.png's top view lies over
the terrain, elevation.png names the patches."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from stairkit.export import plot_gait, plot_map, plot_plan
from stairkit.export.figure import new_figure
from stairkit.scene.colors import HeightColors
from tests.fixtures.gait_plans import stair_walk

RES = 0.02


def _heights() -> np.ndarray:
    """Floor 0, an 8 cm step, a 1.2 m wall and a hole, side by side along x (1 m each)."""
    heights = np.zeros((50, 200), np.float32)
    heights[:, 50:100] = 0.08
    heights[:, 100:150] = 1.2
    heights[:, 150:] = -np.inf
    return heights


def _rgb(fig: Any) -> np.ndarray:
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba())[..., :3].astype(int)


def _pixel(fig: Any, ax: Any, x: float, y: float) -> np.ndarray:
    rgb = _rgb(fig)
    px, py = ax.transData.transform((x, y))
    return rgb[rgb.shape[0] - int(py), int(px)]


def test_plan_colours_tell_floor_step_wall_and_hole_apart() -> None:
    heights = _heights()
    fig = new_figure(figsize=(8, 3))
    ax = fig.subplots()
    extent = (0.0, 4.0, 0.0, 1.0)
    levels = HeightColors.from_heights(heights)
    image = plot_plan.draw_terrain(ax, heights, extent, levels)
    plot_plan.height_colorbar(ax, image, levels, plot_plan.LEGEND["height"])
    colours = [_pixel(fig, ax, x, 0.5) for x in (0.5, 1.5, 2.5)]
    for i in range(3):
        for j in range(i):
            assert np.abs(colours[i] - colours[j]).sum() > 60, (i, j, colours)
    assert all(c.min() < 200 for c in colours)  # none white (white: a hole)
    # The hole: white with black hatching, as the legend says ("white, hatched: hole").
    rgb = _rgb(fig)
    (x0, y0), (x1, y1) = ax.transData.transform([(3.1, 0.1), (3.9, 0.9)])
    hole = rgb[rgb.shape[0] - int(y1): rgb.shape[0] - int(y0), int(x0): int(x1)]
    white = (hole.min(axis=-1) > 235).mean()
    dark = (hole.max(axis=-1) < 120).mean()
    assert white > 0.5 and dark > 0.02, (white, dark)


@pytest.mark.parametrize("values", [[0.0, 0.02, 0.04, 0.06, 1.2], [-0.3, 0.0, 0.01, 0.5],
                                    list(np.linspace(0.0, 0.3, 16)),
                                    list(np.linspace(0.0, 0.3, 40))])
def test_colour_bar_tick_labels_never_overlap(values: list[float]) -> None:
    heights = np.repeat(np.asarray(values, np.float32), 10)[None, :].repeat(10, axis=0)
    fig = new_figure(figsize=(9.0, 3.6))
    ax = fig.subplots()
    levels = HeightColors.from_heights(heights)
    image = plot_plan.draw_terrain(ax, heights, (0.0, 1.0, 0.0, 1.0), levels)
    bar = plot_plan.height_colorbar(ax, image, levels, plot_plan.LEGEND["height"],
                                    fraction=0.035, pad=0.02)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    boxes = [t.get_window_extent(renderer) for t in bar.ax.get_yticklabels()
             if t.get_visible() and t.get_text()]
    assert len(boxes) >= 2
    for i, a in enumerate(boxes):
        for b in boxes[:i]:
            assert not a.overlaps(b), (a, b)


def test_gait_top_view_lies_over_the_terrain(monkeypatch: pytest.MonkeyPatch,
                                             tmp_path: Path) -> None:
    from stairkit.gait.gait import generate_gait
    from stairkit.maps.elevation import ElevationMap
    from stairkit.robot import load_robot

    robot = load_robot("hrp4")
    gait = generate_gait(stair_walk(rise=0.08, n_up=2, n_down=2), robot)
    heights = np.zeros((120, 200), np.float32)
    heights[:, 60:] = 0.08
    emap = ElevationMap(heights=heights, origin=(-1.0, -1.2), resolution=RES)
    figures: list[Any] = []
    monkeypatch.setattr(plot_gait, "save_figure", lambda fig, *a, **k: figures.append(fig))
    plot_gait.draw_gait(tmp_path / "gait.png", gait, robot.foot_size, emap=emap)
    top = [ax for ax in figures[0].axes if ax.get_title() == plot_gait.LEGEND["top"]]
    assert len(top) == 1 and len(top[0].images) == 1
    labels = [ax.get_xlabel() for ax in figures[0].axes]
    assert plot_gait.LEGEND["terrain"] in labels  # its colour bar


def test_elevation_png_names_the_patches(monkeypatch: pytest.MonkeyPatch,
                                         tmp_path: Path) -> None:
    from stairkit.world import load_world

    world = load_world(Path(__file__).resolve().parents[2] / "worlds" / "ditch.yaml")
    from stairkit.maps import rasterize

    emap = rasterize(world)
    figures: list[Any] = []
    monkeypatch.setattr(plot_map, "save_figure", lambda fig, *a, **k: figures.append(fig))
    plot_map.plot_elevation_png(tmp_path / "e.png", emap.heights, emap.origin,
                                emap.resolution, patches=world.patches)
    texts = {t.get_text() for t in figures[0].axes[0].texts}
    assert {"crate-start", "wall-upper", "ditch-middle"} <= texts


@pytest.mark.parametrize("shape", [(50, 300), (300, 300)])
def test_plan_colour_bars_leave_the_axis_labels_visible(shape: tuple[int, int],
                                                        monkeypatch: pytest.MonkeyPatch,
                                                        tmp_path: Path) -> None:
    from tests.fixtures.walks import stairs_plan

    plan = stairs_plan()[0]
    assert plan.swings
    heights = np.zeros(shape, np.float32)
    heights[:, shape[1] // 2:] = 0.08
    figures: list[Any] = []
    monkeypatch.setattr(plot_plan, "save_figure", lambda fig, *a, **k: figures.append(fig))
    plot_plan.draw_plan(tmp_path / "plan.png", heights, (-0.5, -0.5), RES, (0.25, 0.13), plan,
                        None, (3.0, 0.0), 0.3, [("left", 0.0, 0.1, 0.0)], "t")
    fig = figures[0]
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    main = fig.axes[0]
    labels = [main.xaxis.label.get_window_extent(renderer),
              main.yaxis.label.get_window_extent(renderer)]
    labels += [t.get_window_extent(renderer) for t in main.get_xticklabels() if t.get_text()]
    bars = [ax.get_window_extent(renderer) for ax in fig.axes[1:]]
    assert len(bars) == 2  # height and swing apex
    for label in labels:
        for bar in bars:
            assert not label.overlaps(bar), (label, bar)
