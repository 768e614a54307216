"""How the planner's numba kernels are compiled: entry kernels and inner kernels.

An *entry* kernel (:func:`entry_kernel`) is called from Python. An *inner* kernel
(:func:`inner_kernel`, an :class:`InnerKernel`) is what other kernels call: numba then
compiles no CPython wrapper for it (the code that unboxes each Python argument, a large
part of the cold compile of a small kernel taking a
:class:`~stairkit.planner.kernels.tree.TreeView` or a
:class:`~stairkit.planner.kernels.params.SearchParams`). Python code (the tests, which
compare a kernel with its readable twin) may call an inner kernel too: that call goes to
a second, wrapped compilation of the same function, made (and cached under its own name)
only when Python calls it, so a command compiles it only if it calls the kernel from
Python. ``tests/planner/test_inner_kernels.py`` checks that the package's own Python code
never does (that would compile the kernel twice).

Neither kind gets numba's C-callable ``cfunc`` wrapper (``no_cfunc_wrapper``): it serves
only first-class function values, which no kernel uses, and building it is part of every
kernel's cold compile.

Both kinds are made **lazily**: defining a kernel imports nothing; numba is imported and the
dispatcher made when the kernel is first called, asked for a dispatcher attribute, or typed
by a kernel being compiled that names it (numba's ``_numba_type_`` protocol, the one its
own dispatchers use). A module of kernels can therefore be imported without numba:
``stairkit plan`` on a world whose goal the R2 field proves unreachable
(:mod:`~stairkit.planner.kernels.r2_field`, numpy) never imports numba
(``tests/planner/test_proof_imports.py``).
"""

from __future__ import annotations

import functools
import types as pytypes
from collections.abc import Callable
from typing import Any

__all__ = ["ENTRY_OPTIONS", "INNER_OPTIONS", "EntryKernel", "InnerKernel", "entry_kernel",
           "inner_kernel", "is_inner"]

#: numba options of an entry kernel (cached, no cfunc wrapper).
ENTRY_OPTIONS: dict[str, Any] = {"cache": True, "no_cfunc_wrapper": True}

#: numba options of an inner kernel (cached like every kernel, no CPython wrapper).
INNER_OPTIONS: dict[str, Any] = {**ENTRY_OPTIONS, "no_cpython_wrapper": True}


def _njit(func: Callable[..., Any], options: dict[str, Any]) -> Any:
    """The numba dispatcher of ``func`` (numba imported here, on first need)."""
    from numba import njit

    return njit(**options)(func)


class EntryKernel:
    """An entry kernel whose numba dispatcher is made on first use (module docstring).

    Calls, numba's typing and every attribute it does not have itself go to the
    dispatcher (``signatures``, ``stats``, ``compile``, ...).

    Attributes:
        py_func: The Python function.
        targetoptions: numba's options of the dispatcher (:data:`ENTRY_OPTIONS`).
    """

    def __init__(self, func: Callable[..., Any]) -> None:
        """Keep ``func`` (nothing is imported or compiled yet)."""
        self.py_func = func
        self.targetoptions = ENTRY_OPTIONS
        functools.update_wrapper(self, func)  # name, qualname, module, doc, __wrapped__
        self._dispatcher: Any = None

    @property
    def dispatcher(self) -> Any:
        """The numba dispatcher (made on first use)."""
        if self._dispatcher is None:
            self._dispatcher = _njit(self.py_func, ENTRY_OPTIONS)
        return self._dispatcher

    @property
    def _numba_type_(self) -> Any:
        """The numba type of the kernel, when a kernel being compiled calls it."""
        return self.dispatcher._numba_type_

    def __call__(self, *args: Any) -> Any:
        """Run the kernel from Python."""
        return self.dispatcher(*args)

    def __getattr__(self, name: str) -> Any:
        """The dispatcher's attribute ``name``."""
        if name.startswith("__") or name == "_dispatcher":
            raise AttributeError(name)
        return getattr(self.dispatcher, name)


def entry_kernel(func: Callable[..., Any]) -> Any:
    """Compile ``func`` as an entry numba kernel (called from Python and from kernels)."""
    return EntryKernel(func)


class InnerKernel:
    """A kernel compiled without a CPython wrapper for kernels, with a wrapped twin for Python.

    Compiled code that names it calls :attr:`inner` (numba types it as that dispatcher).
    Calling it from Python calls :attr:`python`, the same function compiled with a
    wrapper, cached under the name ``<qualname>__python`` (numba's cache index does not
    tell the two builds apart, so they must not share a name).

    Attributes:
        inner: The wrapper-free dispatcher.
        py_func: The Python function (its body calls other kernels through Python).
    """

    def __init__(self, func: Callable[..., Any]) -> None:
        """Keep ``func``: its dispatchers are made on first use (nothing is compiled yet)."""
        self._inner: Any = None
        self.py_func = func
        functools.update_wrapper(self, func)  # name, qualname, module, doc, __wrapped__
        self._python: Any = None

    @property
    def inner(self) -> Any:
        """The wrapper-free dispatcher (made on first use)."""
        if self._inner is None:
            self._inner = _njit(self.py_func, INNER_OPTIONS)
        return self._inner

    @property
    def _numba_type_(self) -> Any:
        """The numba type of the kernel: that of :attr:`inner`, which compiled callers call."""
        return self.inner._numba_type_

    @property
    def python(self) -> Any:
        """The wrapped twin dispatcher (made on first use)."""
        if self._python is None:
            func = self.py_func
            twin = pytypes.FunctionType(func.__code__, func.__globals__, func.__name__,
                                        func.__defaults__, func.__closure__)
            twin.__qualname__ = f"{func.__qualname__}__python"
            twin.__module__ = func.__module__
            twin.__doc__ = func.__doc__
            self._python = _njit(twin, ENTRY_OPTIONS)
        return self._python

    def __call__(self, *args: Any) -> Any:
        """Run the kernel from Python (through :attr:`python`)."""
        return self.python(*args)


def inner_kernel(func: Callable[..., Any]) -> Any:
    """Compile ``func`` as an inner numba kernel (see :class:`InnerKernel`)."""
    return InnerKernel(func)


def is_inner(kernel: Any) -> bool:
    """Whether ``kernel`` is an :class:`InnerKernel` or a dispatcher without a wrapper."""
    if isinstance(kernel, InnerKernel):
        return True
    return bool(getattr(kernel, "targetoptions", {}).get("no_cpython_wrapper", False))
