"""``gait.npz`` (contract §3): writer and validating reader.

Contract arrays: ``format`` = ``"stairkit.gait/1"``, ``time`` (T,), ``com``, ``com_vel``,
``zmp``, ``box_center`` (T, 3), ``box_yaw`` (T,), ``box_size`` (3,), ``eta``, ``qp_solve_s``
(T,). Extensions: ``com_acc``, ``zmp_vel`` (T, 3), ``v_max``, ``gravity``, ``delta``,
``method``, ``footsteps`` (n, 4) sole poses (x, y, z, yaw), ``footstep_feet`` (n,),
``phase_single`` (T,) bool (single support), ``step`` (T,) step index (-1 before step 0),
``contact`` (T, 2) bool (left, right).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from stairkit.errors import ExportError
from stairkit.gait.gait import Gait
from stairkit.maps.npzfile import ArraySpec, check_time, read_arrays

__all__ = ["GAIT_FORMAT", "GAIT_ARRAYS", "MAX_DURATION_S", "gait_arrays", "write_gait_npz",
           "read_gait_npz"]

GAIT_FORMAT = "stairkit.gait/1"

_SERIES3 = ("com", "com_vel", "zmp", "box_center")
_SERIES1 = ("box_yaw", "qp_solve_s")


def gait_arrays(gait: Gait) -> dict[str, np.ndarray]:
    """Every array of ``gait.npz`` for ``gait``."""
    timeline = gait.timeline
    phases = [timeline.phase(float(t)) for t in gait.time]
    contact = [timeline.contact(float(t)) for t in gait.time]
    return {
        "format": np.array(GAIT_FORMAT),
        "time": gait.time, "com": gait.com, "com_vel": gait.com_vel, "com_acc": gait.com_acc,
        "zmp": gait.zmp, "zmp_vel": gait.zmp_vel, "box_center": gait.box_center,
        "box_yaw": gait.box_yaw, "box_size": gait.box_size, "eta": np.array(gait.eta),
        "qp_solve_s": gait.qp_solve_s, "v_max": np.array(gait.v_max),
        "gravity": np.array(gait.gravity), "delta": np.array(gait.delta),
        "method": np.array(gait.method),
        "footsteps": timeline.poses, "footstep_feet": np.array(timeline.plan.feet()),
        "phase_single": np.array([p.kind == "single" for p in phases]),
        "step": np.array([p.step for p in phases], dtype=np.int64),
        "contact": np.array([[c["left"], c["right"]] for c in contact], dtype=bool),
    }


def write_gait_npz(path: Path | str, gait: Gait) -> None:
    """Write ``gait.npz`` (use an :class:`~stairkit.export.AtomicOutput` staging path).

    Raises:
        ExportError: If the file cannot be written.
    """
    try:
        with open(path, "wb") as handle:
            np.savez(handle, **gait_arrays(gait))  # type: ignore[arg-type]
    except OSError as exc:
        raise ExportError(f"{path}: cannot write gait: {exc.strerror}") from exc


#: Longest gait or replay accepted [s] (an hour of walk).
MAX_DURATION_S = 3600.0
_T3 = ("T", 3)
GAIT_ARRAYS = (
    ArraySpec("format", "text"),
    ArraySpec("time", "float", ("T",)),
    *(ArraySpec(name, "float", _T3, bound=1.0e5) for name in _SERIES3),
    *(ArraySpec(name, "float", ("T",), bound=1.0e5) for name in _SERIES1),
    ArraySpec("box_size", "float", (3,)),
    ArraySpec("eta", "float", ()),
)


def read_gait_npz(path: Path | str) -> dict[str, Any]:
    """Read and validate ``gait.npz`` (docs/formats.md, "gait.npz").

    Returns:
        The arrays by name (0-d arrays of scalars become Python floats/strings).

    Raises:
        DataFileError: If the file is missing, not an npz, of another format, or an array
            is missing, of the wrong dtype or shape, or not finite; ``time`` must increase
            strictly over at most :data:`MAX_DURATION_S`. Each line names the array.
    """
    path = Path(path)
    arrays = read_arrays(path, GAIT_ARRAYS, "a gait file", keep_others=True,
                         file_format=GAIT_FORMAT)
    check_time(path, arrays["time"], MAX_DURATION_S)
    out: dict[str, Any] = {}
    for key, value in arrays.items():
        if value.ndim == 0:
            out[key] = value.item()
        else:
            out[key] = value
    return out
