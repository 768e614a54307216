"""Give the rows of an older ``runs.jsonl`` the planning keys of today's run identity.

Rows written before ``world_key`` / ``robot_key`` existed were identified by the world and
robot files' bytes. This script reads each such row's world and robot files from a
checkout of the commit that ran them (``git archive COMMIT worlds robots | tar -x -C
TREE``), checks that their bytes are the ones the row recorded (``world_sha256``,
``robot_sha256``), and writes the row with its ``world_key``, ``robot_key`` and the
``config_hash`` they give (stairkit.campaign.grid), so that a campaign run from today's
tree skips the runs already made and its report keeps them. Rows that already have keys
are copied unchanged; a row whose files do not match stops the script (exit 2).

    python benchmarks/rekey_runs.py DIR/runs.jsonl --tree TREE -o DIR2/runs.jsonl
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path
from typing import Any

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)

from stairkit.campaign.grid import config_hash, robot_key, world_key
from stairkit.export.atomic import atomic_write_text
from stairkit.robot import load_robot
from stairkit.world import load_world


def _keys(tree: Path, row: dict[str, Any], cache: dict[str, tuple[str, str]]
          ) -> tuple[str, str]:
    rel = Path(row["world_path"]).as_posix().split("/worlds/", 1)[-1]
    path = tree / "worlds" / rel
    if str(path) not in cache:
        world = load_world(path)
        folder = tree / "robots" / world.robot
        robot = load_robot(folder if folder.is_dir() else world.robot,
                           relative_to=path.parent)
        robot_sha = hashlib.sha256((Path(robot.folder) / "robot.yaml").read_bytes()).hexdigest()
        if world.sha256 != row["world_sha256"] or robot_sha != row["robot_sha256"]:
            raise SystemExit(f"{path}: its bytes are not those of the row "
                             f"{row['config_hash'][:12]} (world_sha256 or robot_sha256 "
                             "differs): give the checkout of the commit that ran it")
        cache[str(path)] = (world_key(world), robot_key(robot))
    return cache[str(path)]


def main(argv: list[str] | None = None) -> int:
    """Rekey the rows; return the exit code."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", type=Path, help="the older runs.jsonl")
    parser.add_argument("--tree", type=Path, required=True,
                        help="checkout (worlds/, robots/) of the commit that ran the rows")
    parser.add_argument("-o", "--out", type=Path, required=True, help="runs.jsonl to write")
    args = parser.parse_args(argv)
    cache: dict[str, tuple[str, str]] = {}
    lines, rekeyed = [], 0
    for text in args.runs.read_text().splitlines():
        if not text.strip():
            continue
        row = json.loads(text)
        if not row.get("world_key"):
            row["world_key"], row["robot_key"] = _keys(args.tree, row, cache)
            row["config_hash"] = config_hash(row)
            rekeyed += 1
        lines.append(json.dumps(row, sort_keys=True))
    atomic_write_text(args.out, "\n".join(lines) + "\n")
    print(f"{args.out}: {len(lines)} rows, {rekeyed} rekeyed, "
          f"{len(cache)} world files read from {args.tree}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
