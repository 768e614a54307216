"""Inner numba kernels (no CPython wrapper) are never called from Python code.

:func:`~stairkit.planner.kernels.jit.inner_kernel` compiles a kernel without the wrapper
that unboxes Python arguments, so a call from Python would crash the interpreter. These
tests scan every module of the package, the tests and the benchmarks for such a call.
"""

from __future__ import annotations

import ast
import importlib
import pkgutil
from pathlib import Path

import stairkit.planner.kernels as kernels
from stairkit.planner.kernels.jit import inner_kernel, is_inner

ROOT = Path(__file__).resolve().parents[2]
#: The modules holding inner kernels: the planner's kernels and the gait's QP kernel.
KERNEL_MODULES = [f"{kernels.__name__}.{info.name}" for info in
                  pkgutil.iter_modules(kernels.__path__)] + ["stairkit.gait.active_set"]
#: Their short names (``tree_edit.rewire(...)`` is a call too).
MODULES = {name.rsplit(".", 1)[1] for name in KERNEL_MODULES}


def _inner_names() -> set[str]:
    names = set()
    for module_name in KERNEL_MODULES:
        module = importlib.import_module(module_name)
        for name, value in vars(module).items():
            if is_inner(value) and value.py_func.__module__ == module.__name__:
                names.add(name)
    return names


def _jitted(node: ast.AST) -> bool:
    decorators = getattr(node, "decorator_list", [])
    return any("njit" in ast.unparse(d) or "inner_kernel" in ast.unparse(d) or "jit(" in
               ast.unparse(d) for d in decorators)


def _python_calls(tree: ast.AST, names: set[str]) -> list[tuple[int, str]]:
    """(line, name) of calls of ``names`` (or ``.py_func`` uses) outside compiled functions."""
    found: list[tuple[int, str]] = []

    def visit(node: ast.AST, compiled: bool) -> None:
        for child in ast.iter_child_nodes(node):
            inside = compiled
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
                inside = _jitted(child)
            if isinstance(child, ast.Call) and not compiled:
                func = child.func
                name = func.id if isinstance(func, ast.Name) else (
                    func.attr if isinstance(func, ast.Attribute)
                    and isinstance(func.value, ast.Name) and func.value.id in MODULES else None)
                if name in names:
                    found.append((child.lineno, name))
            if isinstance(child, ast.Attribute) and child.attr == "py_func" and isinstance(
                    child.value, ast.Name) and child.value.id in names:
                found.append((child.lineno, f"{child.value.id}.py_func"))
            visit(child, inside)

    visit(tree, False)
    return found


def test_the_planner_has_inner_kernels() -> None:
    names = _inner_names()
    assert {"rewire", "choose_parent", "attach", "_detach", "solve_small"} <= names


def test_no_python_code_calls_an_inner_kernel() -> None:
    names = _inner_names()
    bad = []
    for folder in ("stairkit", "tests", "benchmarks"):
        for path in sorted((ROOT / folder).rglob("*.py")):
            tree = ast.parse(path.read_text(encoding="utf-8"))
            bad += [f"{path.relative_to(ROOT)}:{line}: {name}"
                    for line, name in _python_calls(tree, names)]
    assert not bad, "inner kernels called from Python:\n" + "\n".join(bad)


def test_the_scan_finds_a_python_call() -> None:
    source = ("@njit(cache=True)\ndef ok(t):\n    attach(t, 1, 0)\n"
              "def bad(t):\n    attach(t, 1, 0)\n    tree_edit.rewire(t)\n"
              "    spec.attach(t)\n    return rewire.py_func\n")
    assert _python_calls(ast.parse(source), {"attach", "rewire"}) == [
        (5, "attach"), (6, "rewire"), (8, "rewire.py_func")]


def test_inner_kernels_compile_without_a_wrapper() -> None:
    def double(x: float) -> float:
        return 2.0 * x

    assert is_inner(inner_kernel(double))
