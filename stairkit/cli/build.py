"""``stairkit build WORLD.yaml [-o DIR]``: compile a world into maps, a scene and pictures."""

from __future__ import annotations

import argparse
import time

from stairkit.cli.common import RawFormatter, add_output_option, output_dir

__all__ = ["add_parser", "run"]

DESCRIPTION = """\
Compile a world file (contract §1) into the files every later command uses:

  elevation.npz   heights float32 (ny, nx), row iy is y; holes -inf; origin, resolution
  clearance.npz   distance [m] from each cell centre to the nearest cell whose height
                  differs by more than the robot's step height bound; threshold
  scene.xml       self-contained MuJoCo MJCF: terrain as boxes, the robot at its start
  elevation.png   top view with a height colour bar, clearance, start feet and goal
  terrain.ply     one point per finite cell (centre x, y, height), coloured by height

A bad world file is rejected (exit 2) before anything is written; files appear all at
once when the command succeeds. Formats: docs/formats.md.

example:
  stairkit build worlds/maze.yaml             # writes build/maze/
  stairkit build worlds/rod.yaml -o /tmp/rod
"""


def add_parser(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Register ``build`` on the command's subparsers."""
    parser = sub.add_parser(
        "build", help="compile a world: elevation and clearance maps, MJCF scene, pictures",
        description=DESCRIPTION, formatter_class=RawFormatter,
    )
    parser.add_argument("world", metavar="WORLD.yaml", help="world file (see docs/worlds.md)")
    add_output_option(parser)
    parser.add_argument("--no-robot", action="store_true",
                        help="terrain only: leave the robot out of scene.xml")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Build the world named by ``args.world``; return the exit code."""
    from stairkit.cli.pipeline import prepare_world
    from stairkit.progress import current

    reporter = current()
    t0 = time.perf_counter()
    prepared = prepare_world(args.world)
    world = prepared.world
    robot = None if args.no_robot else prepared.robot
    with reporter.stage("scene"):
        from stairkit.scene import build_scene

        scene = build_scene(prepared.emap, robot, world.start, name=world.name)
    folder = output_dir(args, world.name)
    with reporter.stage("writing", what=f"{folder}/"):
        from stairkit.export.atomic import AtomicOutput
        from stairkit.export.build_files import write_build_files

        with AtomicOutput(folder) as out:
            summary = write_build_files(out, world, prepared.robot, prepared.emap,
                                        prepared.clearance, scene)
    for name, seconds in summary.seconds.items():
        reporter.detail(f"{name}: {seconds:.2f} s")
    elapsed = time.perf_counter() - t0
    resolution = float(prepared.emap.resolution)
    reporter.record(world=world.name, output=str(folder), nx=summary.nx, ny=summary.ny,
                    resolution_m=resolution, finite_cells=summary.n_finite,
                    heights=summary.n_heights, boxes=summary.n_boxes,
                    files_s=summary.seconds)
    print(
        f"{world.name}: {summary.nx} x {summary.ny} cells ({resolution:g} m, "
        f"{summary.n_finite} finite), {summary.n_heights} distinct heights, "
        f"{summary.n_boxes} boxes; built in {elapsed:.2f} s -> {folder}/"
    )
    return 0
