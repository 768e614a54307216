"""The package layout of docs/architecture.md: imports flow one way along the pipeline."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ORDER = ["errors", "progress", "world", "robot", "maps", "scene", "planner", "gait", "control",
         "sim", "export", "testing", "campaign", "cli"]
PACKAGE = Path(__file__).resolve().parents[1] / "stairkit"
#: Layers inside stairkit/planner (docs/architecture.md): the compiled kernels; the plans,
#: problem, checker and outcome at the top of the folder; the off-line planners; the
#: on-line planner (which may use the off-line budget); the public API.
PLANNER_LAYERS = ["kernels", "plans", "offline", "online", "api"]
#: Longest module (docs/architecture.md: split by concept beyond it) [lines].
MAX_LINES = 400


def _stage(module: str) -> str | None:
    parts = module.split(".")
    if parts[0] != "stairkit" or len(parts) < 2:
        return None
    if (PACKAGE / f"{parts[1]}.py").is_file() and parts[1] != "__main__":
        return "errors"  # top-level modules (errors, resources) come before every stage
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
    if own is None:  # stairkit/__init__.py, __main__.py, errors.py, resources.py, progress.py
        own = {"__main__.py": "cli", "progress.py": "progress"}.get(rel.name, "errors")
    assert own in ORDER, f"stairkit/{rel}: package {own!r} is not in the pipeline order"
    for line, module in _imports(path):
        stage = _stage(module)
        if stage is None or stage == own:
            continue
        assert stage in ORDER, f"stairkit/{rel}:{line}: unknown package {module}"
        assert ORDER.index(stage) < ORDER.index(own), (
            f"stairkit/{rel}:{line}: {own} imports {module}, a later stage of the pipeline"
        )


def _planner_layer(parts: tuple[str, ...]) -> str:
    """Layer of a module below stairkit/planner, from its path parts after ``planner``."""
    if not parts or parts[0] in ("__init__", "__init__.py", "api", "api.py"):
        return "api"
    if parts[0] in ("kernels", "offline", "online"):
        return parts[0]
    return "plans"


_PLANNER_MODULES = [p for p in _modules() if p.relative_to(PACKAGE).parts[0] == "planner"]


@pytest.mark.parametrize("path", _PLANNER_MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_planner_layers_import_downwards(path: Path) -> None:
    own = _planner_layer(path.relative_to(PACKAGE).parts[1:])
    for line, module in _imports(path):
        parts = module.split(".")
        if parts[:2] != ["stairkit", "planner"]:
            continue
        layer = _planner_layer(tuple(parts[2:]))
        assert PLANNER_LAYERS.index(layer) <= PLANNER_LAYERS.index(own), (
            f"stairkit/{path.relative_to(PACKAGE)}:{line}: the {own} layer imports {module}, "
            f"of the later {layer} layer"
        )


def test_planner_layers_cover_the_folder() -> None:
    folders = {p.name for p in (PACKAGE / "planner").iterdir()
               if p.is_dir() and p.name != "__pycache__"}
    assert folders == {"kernels", "offline", "online"}


def test_planner_modules_stay_short() -> None:
    long = [f"{p.relative_to(PACKAGE)} ({n} lines)" for p in _PLANNER_MODULES
            if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_LINES]
    assert not long, f"modules over {MAX_LINES} lines (split them by concept): {long}"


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


def test_sim_online_walk_is_its_own_subpackage() -> None:
    """The on-line walk's modules live in stairkit/sim/online/, not beside the off-line walk."""
    sim = PACKAGE / "sim"
    stray = sorted(p.name for p in sim.glob("online*.py"))
    assert not stray, f"on-line modules at the top of stairkit/sim (move to sim/online/): {stray}"
    online = {p.stem for p in (sim / "online").glob("*.py")}
    assert {"__init__", "walk", "timing", "gait", "stop", "checks", "result"} <= online


def test_every_package_folder_has_an_init_with_all() -> None:
    """Each folder of stairkit/ is a regular package whose ``__init__`` declares ``__all__``.

    A folder without ``__init__.py`` is an implicit namespace package: it has no docstring,
    no public API and is found only by namespace-aware packaging.
    """
    folders = sorted({p.parent for p in _modules()} - {PACKAGE})
    missing = [str(f.relative_to(PACKAGE)) for f in folders if not (f / "__init__.py").is_file()]
    assert not missing, f"package folders without __init__.py: {missing}"
    for folder in folders:
        tree = ast.parse((folder / "__init__.py").read_text(encoding="utf-8"))
        targets = [t for n in tree.body if isinstance(n, ast.Assign) for t in n.targets]
        targets += [n.target for n in tree.body if isinstance(n, ast.AnnAssign)]
        names = {t.id for t in targets if isinstance(t, ast.Name)}
        rel = folder.relative_to(PACKAGE)
        assert "__all__" in names, f"stairkit/{rel}/__init__.py has no __all__"
