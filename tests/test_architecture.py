"""The package layout of docs/architecture.md: imports flow one way along the pipeline."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ORDER = ["errors", "world", "robot", "maps", "scene", "planner", "gait", "control", "sim",
         "export", "campaign",
         "cli"]
PACKAGE = Path(__file__).resolve().parents[1] / "stairkit"


def _stage(module: str) -> str | None:
    parts = module.split(".")
    if parts[0] != "stairkit" or len(parts) < 2:
        return None
    return parts[1]


def _imports(path: Path) -> list[tuple[int, str]]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.append((node.lineno, node.module))
    return found


def _modules() -> list[Path]:
    return sorted(p for p in PACKAGE.rglob("*.py") if "__pycache__" not in p.parts)


@pytest.mark.parametrize("path", _modules(), ids=lambda p: str(p.relative_to(PACKAGE)))
def test_imports_flow_one_way(path: Path) -> None:
    rel = path.relative_to(PACKAGE)
    own = rel.parts[0] if len(rel.parts) > 1 else None
    if own is None:  # stairkit/__init__.py, __main__.py, errors.py
        own = "cli" if rel.name == "__main__.py" else "errors"
    assert own in ORDER, f"stairkit/{rel}: package {own!r} is not in the pipeline order"
    for line, module in _imports(path):
        stage = _stage(module)
        if stage is None or stage == own:
            continue
        assert stage in ORDER, f"stairkit/{rel}:{line}: unknown package {module}"
        assert ORDER.index(stage) < ORDER.index(own), (
            f"stairkit/{rel}:{line}: {own} imports {module}, a later stage of the pipeline"
        )


def test_every_module_declares_all() -> None:
    missing = []
    for path in _modules():
        if path.name in ("__main__.py",):
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        names = {t.id for node in tree.body if isinstance(node, ast.Assign)
                 for t in node.targets if isinstance(t, ast.Name)}
        names |= {node.target.id for node in tree.body
                  if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name)}
        if "__all__" not in names:
            missing.append(str(path.relative_to(PACKAGE)))
    assert not missing, f"modules without __all__: {missing}"
