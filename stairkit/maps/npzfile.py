"""Reading and writing the map ``.npz`` files of contract §3, with validation on load."""

from __future__ import annotations

import math
import zipfile
from pathlib import Path

import numpy as np

from stairkit.errors import ExportError

__all__ = ["write_npz", "read_npz", "read_grid_frame", "npz_error"]


def npz_error(path: str | Path, key: str, what: str) -> ExportError:
    """``PATH: KEY: what was expected`` as an :class:`ExportError`."""
    return ExportError(f"{path}: {key}: {what}")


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


def read_npz(path: str | Path, ndims: dict[str, int]) -> dict[str, np.ndarray]:
    """Load the named arrays of an ``.npz`` (no pickles) and check their dimensions.

    Args:
        path: The file.
        ndims: Required array names and their number of dimensions.

    Returns:
        The arrays, by name.

    Raises:
        ExportError: If the file is missing or unreadable, or an array is missing or has
            the wrong number of dimensions.
    """
    try:
        with np.load(path, allow_pickle=False) as data:
            if not hasattr(data, "files"):
                raise ExportError(f"{path}: expected an .npz archive, got a single array")
            missing = [key for key in ndims if key not in data.files]
            if missing:
                raise ExportError(f"{path}: missing arrays {', '.join(missing)} (expected "
                                  f"{', '.join(ndims)})")
            arrays = {key: np.asarray(data[key]) for key in ndims}
    except ExportError:
        raise
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        raise ExportError(f"{path}: cannot read as .npz ({exc})".splitlines()[0]) from exc
    for key, ndim in ndims.items():
        if arrays[key].ndim != ndim:
            raise npz_error(path, key, f"expected {ndim} dimension(s), got shape "
                            f"{arrays[key].shape}")
    return arrays


def read_grid_frame(path: str | Path, arrays: dict[str, np.ndarray]) -> tuple[np.ndarray, float]:
    """Validated ``origin`` (2,) float64 and ``resolution`` (positive) of a map file."""
    origin = arrays["origin"]
    if origin.shape != (2,) or not np.issubdtype(origin.dtype, np.floating) \
            or not np.all(np.isfinite(origin)):
        raise npz_error(path, "origin", f"expected 2 finite floats [xmin, ymin], got "
                        f"{origin.dtype} {origin.shape}")
    resolution = arrays["resolution"]
    if not np.issubdtype(resolution.dtype, np.floating):
        raise npz_error(path, "resolution", f"expected a float scalar, got {resolution.dtype}")
    value = float(resolution)
    if not (math.isfinite(value) and value > 0):
        raise npz_error(path, "resolution", f"expected a positive number, got {value}")
    return origin.astype(np.float64), value
