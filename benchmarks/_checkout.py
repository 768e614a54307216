"""Make a benchmark measure the stairkit of the checkout it lives in.

``python benchmarks/X.py`` puts ``benchmarks/`` first on ``sys.path``, not the checkout's
root, so ``import stairkit`` found the *installed* package: run from a second worktree, a
benchmark measured the installed tree, not its own (found by online14, 2026-12-25). Each
benchmark imports this module before stairkit; it puts this checkout's root first on
``sys.path`` unless ``PYTHONPATH`` names the tree to measure (the baselines that the
benchmarks run in subprocesses, ``--baseline DIR``, set it).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

__all__ = ["ROOT", "TREE"]

#: The root of this checkout.
ROOT = Path(__file__).resolve().parents[1]

if not os.environ.get("PYTHONPATH"):
    sys.path.insert(0, str(ROOT))

#: The tree whose stairkit this process measures (what ``PYTHONPATH`` names, else ROOT).
TREE = Path(os.environ["PYTHONPATH"].split(os.pathsep)[0]).resolve() if os.environ.get(
    "PYTHONPATH") else ROOT
