"""Off-line footstep planners on a fully known map: RRT* (paper §3.2) and weighted A* (§5).

The two entry points are loaded on first use: importing one module of the folder (the
failure explanation of ``stairkit plan``'s early exit) does not load both planners.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from stairkit.planner.offline.astar import run_astar
    from stairkit.planner.offline.rrtstar import run_rrtstar

__all__ = ["run_astar", "run_rrtstar"]

_WHERE = {"run_astar": "astar", "run_rrtstar": "rrtstar"}


def __getattr__(name: str) -> Any:
    """``run_astar`` and ``run_rrtstar``, each imported from its module on first use."""
    if name not in _WHERE:
        raise AttributeError(f"module 'stairkit.planner.offline' has no attribute {name!r}")
    return getattr(importlib.import_module(f"stairkit.planner.offline.{_WHERE[name]}"), name)
