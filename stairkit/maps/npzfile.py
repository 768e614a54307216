"""Strict reading (and writing) of the ``.npz`` files of contract §3.

Every ``.npz`` stairkit reads back (``elevation.npz``, ``clearance.npz``, ``gait.npz``,
``replay.npz``) goes through :func:`read_arrays`: a regular file, a zip archive whose
members' uncompressed sizes are summed before anything is decompressed (no zip bomb), no
pickles (``allow_pickle=False``), and a schema of :class:`ArraySpec` rows checked array by
array (dtype, shape with named dimensions shared between arrays, finite values within a
bound). Every problem is collected and raised as one
:class:`~stairkit.errors.DataFileError` whose lines read ``FILE: ARRAY: expected ...``.
"""

from __future__ import annotations

import math
import stat
import zipfile
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from stairkit.errors import DataFileError, ExportError

__all__ = ["ArraySpec", "MAX_NPZ_BYTES", "MAX_TEXT_BYTES", "write_npz", "read_arrays",
           "read_npz", "read_grid_frame", "npz_error", "check_time"]

#: Largest total uncompressed size of the arrays of one file [bytes].
MAX_NPZ_BYTES = 4_000_000_000
#: Longest text array (a scene MJCF) [characters].
MAX_TEXT_BYTES = 64_000_000


@dataclass(frozen=True)
class ArraySpec:
    """One array of an ``.npz`` schema.

    Attributes:
        name: The array name in the archive.
        dtype: ``float``, ``int``, ``bool`` or ``text`` (a 0-d string).
        shape: One entry per dimension: an int (exact), a name (the same length wherever
            the name appears, for example ``"T"``), or ``"*"`` (any length).
        min_len: Least length of every named or ``*`` dimension.
        nan: Whether NaN values are accepted (unknown cells).
        neg_inf: Whether ``-inf`` is accepted (holes).
        bound: Largest absolute finite value, or None.
        required: Whether the array must be present.
    """

    name: str
    dtype: str
    shape: tuple[int | str, ...] = ()
    min_len: int = 1
    nan: bool = False
    neg_inf: bool = False
    bound: float | None = 1.0e9
    required: bool = True


def npz_error(path: str | Path, key: str, what: str) -> DataFileError:
    """``PATH: KEY: what was expected`` as a :class:`DataFileError`."""
    return DataFileError([f"{path}: {key}: {what}"])


def write_npz(path: str | Path, **arrays: np.ndarray) -> None:
    """Write ``arrays`` to ``path`` exactly (no ``.npz`` suffix added), uncompressed.

    Raises:
        ExportError: If the file cannot be written.
    """
    try:
        with open(path, "wb") as handle:
            np.savez(handle, **arrays)  # type: ignore[arg-type]
    except OSError as exc:
        raise ExportError(f"{path}: cannot write ({exc.strerror or exc})") from exc


def _open_checks(path: Path) -> str | None:
    try:
        info = path.stat()
    except OSError as exc:
        return f"cannot read ({exc.strerror or exc})"
    if not stat.S_ISREG(info.st_mode):
        return "expected a regular file"
    try:
        with zipfile.ZipFile(path) as archive:
            members = archive.infolist()
    except (zipfile.BadZipFile, OSError, ValueError, EOFError, NotImplementedError) as exc:
        # NotImplementedError: zipfile's "zip file version 6.4" or unsupported compression
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        return f"cannot read as an .npz (zip) archive ({reason})"
    total = sum(m.file_size for m in members)
    if total > MAX_NPZ_BYTES:
        return f"expected at most {MAX_NPZ_BYTES} bytes of arrays, the archive holds {total}"
    return None


def _check(spec: ArraySpec, array: np.ndarray, dims: dict[str, int]) -> str | None:
    kind = array.dtype.kind
    wanted = {"float": "f", "int": "iu", "bool": "b", "text": "U"}[spec.dtype]
    if kind not in wanted:
        return f"expected {spec.dtype} values, got dtype {array.dtype}"
    if spec.dtype == "text":
        if array.ndim != 0 or array.dtype.itemsize // 4 > MAX_TEXT_BYTES:
            return f"expected one text of at most {MAX_TEXT_BYTES} characters, got shape " \
                   f"{array.shape}"
        return None
    if array.ndim != len(spec.shape):
        return f"expected {len(spec.shape)} dimension(s) {spec.shape}, got shape {array.shape}"
    for axis, (want, got) in enumerate(zip(spec.shape, array.shape)):
        if isinstance(want, int):
            if got != want:
                return f"expected shape {spec.shape}, got {array.shape} (axis {axis})"
            continue
        if got < spec.min_len:
            return f"expected at least {spec.min_len} along axis {axis}, got shape {array.shape}"
        if want != "*":
            if dims.setdefault(want, got) != got:
                return f"expected {dims[want]} along axis {axis} ({want}, as in the other " \
                       f"arrays), got shape {array.shape}"
    if kind == "f":
        bad = ~np.isfinite(array)
        if spec.nan:
            bad &= ~np.isnan(array)
        if spec.neg_inf:
            bad &= ~np.isneginf(array)
        if bad.any():
            index = tuple(int(i) for i in np.argwhere(bad)[0])
            return f"expected finite values, got {array[index]} at {list(index)}"
    if spec.bound is not None and kind in "fiu" and array.size:
        finite = array[np.isfinite(array)] if kind == "f" else array
        if finite.size and float(np.max(np.abs(finite.astype(np.float64)))) > spec.bound:
            return f"expected values within ±{spec.bound:g}, got {np.max(np.abs(finite)):g}"
    return None


def read_arrays(path: str | Path, specs: Sequence[ArraySpec], what: str,
                keep_others: bool = False, file_format: str | None = None
                ) -> dict[str, np.ndarray]:
    """Read and check the arrays of an ``.npz`` file against a schema.

    Args:
        path: The file.
        specs: The schema.
        what: What the file is, for messages (``a replay file``).
        keep_others: Also return the arrays the schema does not name (unchecked beyond
            loading without pickles).
        file_format: The text the ``format`` array must hold (checked first).

    Returns:
        The arrays by name.

    Raises:
        DataFileError: Every problem, one line each: ``FILE: ARRAY: expected ...``.
    """
    file = Path(path)
    problem = _open_checks(file)
    if problem:
        raise DataFileError([f"{file}: {problem} ({what})"])
    errors: list[str] = []
    arrays: dict[str, np.ndarray] = {}
    dims: dict[str, int] = {}
    try:
        with np.load(file, allow_pickle=False) as data:
            if not hasattr(data, "files"):
                raise DataFileError([f"{file}: expected an .npz archive ({what})"])
            names = [s.name for s in specs]
            if file_format is not None and "format" in data.files:
                found = data["format"]
                if found.dtype.kind != "U" or found.ndim != 0 or str(found) != file_format:
                    raise npz_error(file, "format", f"expected {file_format!r}, got "
                                    f"{str(found)[:80]!r}")
            missing = [s.name for s in specs if s.required and s.name not in data.files]
            if missing:
                raise DataFileError([f"{file}: {', '.join(missing)}: missing (expected {what} "
                                     f"with arrays {', '.join(names)})"])
            for name in names + ([n for n in data.files if n not in names] if keep_others
                                 else []):
                spec = next((s for s in specs if s.name == name), None)
                if name not in data.files:
                    continue
                try:
                    array = np.asarray(data[name])
                except (ValueError, OSError, EOFError, zipfile.BadZipFile, zlib.error,
                        MemoryError, NotImplementedError) as exc:
                    reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
                    errors.append(f"{file}: {name}: cannot read the array ({reason})")
                    continue
                why = _check(spec, array, dims) if spec is not None else None
                if why:
                    errors.append(f"{file}: {name}: {why}")
                arrays[name] = array
    except DataFileError:
        raise
    except (OSError, ValueError, EOFError, zipfile.BadZipFile, zlib.error,
            NotImplementedError) as exc:
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        errors.append(f"{file}: cannot read as .npz ({reason})")
    if errors:
        raise DataFileError(errors)
    return arrays


def check_time(path: str | Path, time: np.ndarray, max_duration: float) -> None:
    """A time array [s]: strictly increasing from >= 0, lasting at most ``max_duration``.

    Raises:
        DataFileError: Naming the array and the first bad sample.
    """
    if time.size and (time[0] < 0 or time[-1] - time[0] > max_duration):
        raise npz_error(path, "time", f"expected times from >= 0 s spanning at most "
                        f"{max_duration:g} s, got {time[0]:g} .. {time[-1]:g}")
    steps = np.diff(time)
    if steps.size and not np.all(steps > 0):
        k = int(np.flatnonzero(~(steps > 0))[0])
        raise npz_error(path, "time", f"expected strictly increasing times, got {time[k]:g} "
                        f"then {time[k + 1]:g} at sample {k + 1}")


def read_npz(path: str | Path, ndims: dict[str, int]) -> dict[str, np.ndarray]:
    """Load the named float arrays of a map ``.npz`` (no pickles) with their dimensions.

    Args:
        path: The file.
        ndims: Required array names and their number of dimensions (any lengths).

    Returns:
        The arrays, by name.

    Raises:
        DataFileError: As :func:`read_arrays`.
    """
    specs = [ArraySpec(k, "float", ("*",) * n, nan=True, neg_inf=True, bound=None)
             for k, n in ndims.items()]
    return read_arrays(path, specs, "a map file")


def read_grid_frame(path: str | Path, arrays: dict[str, np.ndarray]) -> tuple[np.ndarray, float]:
    """Validated ``origin`` (2,) float64 and ``resolution`` (positive) of a map file."""
    origin = arrays["origin"]
    if origin.shape != (2,) or not np.all(np.isfinite(origin)) \
            or np.max(np.abs(origin)) > 1.0e4:
        raise npz_error(path, "origin", f"expected 2 finite floats [xmin, ymin] within "
                        f"±1e4 m, got {origin.dtype} {origin.shape}")
    value = float(arrays["resolution"])
    if not (math.isfinite(value) and 1e-4 <= value <= 100.0):
        raise npz_error(path, "resolution", f"expected a number in [1e-4, 100] m, got {value}")
    return origin.astype(np.float64), value
