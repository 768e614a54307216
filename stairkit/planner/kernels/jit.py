"""How the planner's numba kernels are compiled: entry kernels and inner kernels.

An *entry* kernel (``@njit(cache=True)``) is called from Python. An *inner* kernel
(:func:`inner_kernel`) is called only by other kernels: numba then compiles no CPython
wrapper for it (the code that unboxes each Python argument, a large part of the cold
compile of a small kernel taking a :class:`~stairkit.planner.kernels.tree.TreeView` or a
:class:`~stairkit.planner.kernels.params.SearchParams`). Calling an inner kernel from
Python would crash the interpreter, so ``tests/planner/test_inner_kernels.py`` checks
that no Python code of the package or of the tests calls one; their readable twins are
those of the entry kernels that call them.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from numba import njit

__all__ = ["INNER_OPTIONS", "inner_kernel", "is_inner"]

#: numba options of an inner kernel (cached like every kernel, no CPython wrapper).
INNER_OPTIONS: dict[str, Any] = {"cache": True, "no_cpython_wrapper": True}


def inner_kernel(func: Callable[..., Any]) -> Any:
    """Compile ``func`` as an inner numba kernel (called only by other kernels)."""
    return njit(**INNER_OPTIONS)(func)


def is_inner(dispatcher: Any) -> bool:
    """Whether a numba dispatcher was made by :func:`inner_kernel`."""
    return bool(getattr(dispatcher, "targetoptions", {}).get("no_cpython_wrapper", False))
