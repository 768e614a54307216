"""Inner numba kernels (no CPython wrapper) and the Python calls of them.

:func:`~stairkit.planner.kernels.jit.inner_kernel` compiles a kernel without the wrapper
that unboxes Python arguments; a Python call goes to a second, wrapped build of it
(:class:`~stairkit.planner.kernels.jit.InnerKernel`). The package's own Python code must
not call one (the command would compile the kernel twice), and a raw wrapper-free numba
dispatcher (the gait's helpers) must not be called from any Python code, since that
would crash the interpreter. These tests scan the package, the tests and the benchmarks.
"""

from __future__ import annotations

import ast
import importlib
import pkgutil
from pathlib import Path

import numpy as np
from numba import njit

import stairkit.planner.kernels as kernels
from stairkit.planner.kernels.jit import InnerKernel, inner_kernel, is_inner

ROOT = Path(__file__).resolve().parents[2]
#: The modules holding inner kernels: the planner's kernels and the gait's QP kernel.
KERNEL_MODULES = [f"{kernels.__name__}.{info.name}" for info in
                  pkgutil.iter_modules(kernels.__path__)] + ["stairkit.gait.active_set"]
#: Their short names (``tree_edit.rewire(...)`` is a call too).
MODULES = {name.rsplit(".", 1)[1] for name in KERNEL_MODULES}


def _inner_names(raw_only: bool = False) -> set[str]:
    """Names of the inner kernels (``raw_only``: those without a Python twin)."""
    names = set()
    for module_name in KERNEL_MODULES:
        module = importlib.import_module(module_name)
        for name, value in vars(module).items():
            if raw_only and isinstance(value, InnerKernel):
                continue
            if is_inner(value) and value.py_func.__module__ == module.__name__:
                names.add(name)
    return names


def _jitted(node: ast.AST) -> bool:
    decorators = getattr(node, "decorator_list", [])
    return any("njit" in ast.unparse(d) or "_kernel" in ast.unparse(d) or "jit(" in
               ast.unparse(d) for d in decorators)


def _compiled_by_call(tree: ast.AST) -> set[str]:
    """Functions compiled by a call rather than a decorator (``entry_kernel(loop)``)."""
    return {node.args[0].id for node in ast.walk(tree)
            if isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Name)
            and ("_kernel" in ast.unparse(node.func) or "njit" in ast.unparse(node.func))}


def _python_calls(tree: ast.AST, names: set[str]) -> list[tuple[int, str]]:
    """(line, name) of calls of ``names`` (or ``.py_func`` uses) outside compiled functions."""
    found: list[tuple[int, str]] = []
    by_call = _compiled_by_call(tree)

    def visit(node: ast.AST, compiled: bool) -> None:
        for child in ast.iter_child_nodes(node):
            inside = compiled
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
                inside = _jitted(child) or getattr(child, "name", None) in by_call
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


def _scan(folders: tuple[str, ...], names: set[str]) -> list[str]:
    bad = []
    for folder in folders:
        for path in sorted((ROOT / folder).rglob("*.py")):
            tree = ast.parse(path.read_text(encoding="utf-8"))
            bad += [f"{path.relative_to(ROOT)}:{line}: {name}"
                    for line, name in _python_calls(tree, names)]
    return bad


def test_no_python_code_calls_a_wrapper_free_dispatcher() -> None:
    bad = _scan(("stairkit", "tests", "benchmarks"), _inner_names(raw_only=True))
    assert not bad, "wrapper-free kernels called from Python:\n" + "\n".join(bad)


def test_the_package_never_calls_an_inner_kernel_from_python() -> None:
    bad = _scan(("stairkit",), _inner_names())
    assert not bad, "inner kernels called from the package's Python code:\n" + "\n".join(bad)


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
    assert is_inner(njit(no_cpython_wrapper=True)(double))
    assert not is_inner(njit(double))


def _bump(values: np.ndarray, i: int) -> float:
    values[i] += 1.0
    return 2.0 * values[i]


BUMP = inner_kernel(_bump)


@njit
def _bump_twice(values: np.ndarray) -> float:
    return BUMP(values, 0) + BUMP(values, 1)


def test_an_inner_kernel_runs_from_python_and_from_a_kernel() -> None:
    values = np.zeros(3)
    assert _bump_twice(values) == 4.0
    assert BUMP(values, 2) == 2.0  # through the wrapped twin, not the inner build
    assert values.tolist() == [1.0, 1.0, 1.0]
    assert BUMP.inner.signatures and BUMP.python.signatures
    assert BUMP.python.py_func.__qualname__ == "_bump__python"
    assert BUMP.inner.targetoptions["no_cpython_wrapper"]
