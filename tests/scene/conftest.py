from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
BUNDLED_WORLDS = sorted((REPO / "worlds").glob("*.yaml")) + sorted(
    (REPO / "tests" / "data").glob("*.yaml")
)
