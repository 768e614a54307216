"""How the planner's numba kernels are compiled: entry kernels and inner kernels.

An *entry* kernel (:func:`entry_kernel`) is called from Python. An *inner* kernel
(:func:`inner_kernel`) is called only by other kernels: numba then compiles no CPython
wrapper for it (the code that unboxes each Python argument, a large part of the cold
compile of a small kernel taking a :class:`~stairkit.planner.kernels.tree.TreeView` or a
:class:`~stairkit.planner.kernels.params.SearchParams`). Calling an inner kernel from
Python would crash the interpreter, so ``tests/planner/test_inner_kernels.py`` checks
that no Python code of the package or of the tests calls one; their readable twins are
those of the entry kernels that call them.

Neither kind gets numba's C-callable ``cfunc`` wrapper (``no_cfunc_wrapper``): it serves
only first-class function values, which no kernel uses, and building it is part of every
kernel's cold compile.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from numba import njit

__all__ = ["ENTRY_OPTIONS", "INNER_OPTIONS", "entry_kernel", "inner_kernel", "is_inner"]

#: numba options of an entry kernel (cached, no cfunc wrapper).
ENTRY_OPTIONS: dict[str, Any] = {"cache": True, "no_cfunc_wrapper": True}

#: numba options of an inner kernel (cached like every kernel, no CPython wrapper).
INNER_OPTIONS: dict[str, Any] = {**ENTRY_OPTIONS, "no_cpython_wrapper": True}


def entry_kernel(func: Callable[..., Any]) -> Any:
    """Compile ``func`` as an entry numba kernel (called from Python and from kernels)."""
    return njit(**ENTRY_OPTIONS)(func)


def inner_kernel(func: Callable[..., Any]) -> Any:
    """Compile ``func`` as an inner numba kernel (called only by other kernels)."""
    return njit(**INNER_OPTIONS)(func)


def is_inner(dispatcher: Any) -> bool:
    """Whether a numba dispatcher was made by :func:`inner_kernel`."""
    return bool(getattr(dispatcher, "targetoptions", {}).get("no_cpython_wrapper", False))
