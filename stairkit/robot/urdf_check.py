"""Checks of a robot's URDF before any library reads it: robot folders are untrusted input.

The URDF is parsed here with the standard library's expat parser, with every document type
declaration refused (so no entity is ever declared: no billion-laughs expansion, no
external entity; this is what ``defusedxml`` does, without adding a dependency for one
check). Then:

* every file the URDF names (``<mesh filename>``, ``<texture filename>``, ``package://``
  and ``file://`` URIs included) must resolve, symbolic links followed, to a regular file
  inside the robot folder;
* every ``<inertial>`` has a positive finite mass and a valid inertia tensor (finite,
  positive definite, principal moments obeying the triangle inequality);
* every ``origin`` holds finite numbers;
* the frames robot.yaml names (soles, camera, torso) are links of the URDF.

Errors name the URDF file and line, or robot.yaml's line for a frame.
"""

from __future__ import annotations

import math
import stat
import xml.parsers.expat
from pathlib import Path
from typing import Any

import numpy as np

from stairkit.errors import RobotError
from stairkit.world.checker import Checker
from stairkit.world.yamldoc import KeyPath

__all__ = ["MAX_URDF_BYTES", "MAX_URDF_ELEMENTS", "check_urdf", "inside_folder",
           "resolve_urdf_file"]

#: Largest URDF accepted [bytes].
MAX_URDF_BYTES = 20_000_000
#: Most XML elements in a URDF.
MAX_URDF_ELEMENTS = 200_000
_TENSOR_TOLERANCE = 1e-9


class _DoctypeRefused(Exception):
    """The document declares a document type (entities are refused with it)."""


def inside_folder(path: Path, folder: Path) -> bool:
    """Whether ``path``, symbolic links resolved, lies inside ``folder`` (resolved)."""
    try:
        path.resolve().relative_to(folder.resolve())
    except (ValueError, OSError, RuntimeError):
        return False
    return True


def resolve_urdf_file(uri: str, urdf_dir: Path, folder: Path) -> tuple[Path | None, str]:
    """Where a file named in a URDF lies, or None with the reason it is refused.

    ``package://NAME/rest`` is looked up as ``rest`` in the robot folder (the folder is the
    package), ``file://`` URIs and plain paths relative to the URDF's folder.
    """
    if uri.startswith("package://"):
        rest = uri[len("package://"):].split("/", 1)
        if len(rest) < 2 or not rest[1]:
            return None, "a package:// URI without a file path"
        candidate = folder / rest[1]
    elif uri.startswith("file://"):
        candidate = Path(uri[len("file://"):])
    elif "://" in uri:
        return None, "a URI scheme other than package:// or file://"
    else:
        candidate = Path(uri)
    if "\0" in uri:
        return None, "a NUL character in the path"
    if not candidate.is_absolute():
        candidate = urdf_dir / candidate
    if not inside_folder(candidate, folder):
        return None, f"a file outside the robot folder {folder}"
    try:
        mode = candidate.resolve().stat().st_mode
    except OSError:
        return None, "a file that does not exist"
    if not stat.S_ISREG(mode):
        return None, "a regular file (special files and folders are refused)"
    return candidate.resolve(), ""


_Element = tuple[str, dict[str, str], int, tuple[str, ...]]


def _parse(data: bytes, source: str) -> tuple[list[_Element], list[str]]:
    """Elements as (tag, attributes, line, ancestor tags), or the parse errors."""
    parser = xml.parsers.expat.ParserCreate()
    elements: list[_Element] = []
    stack: list[str] = []

    def refuse(*_: Any) -> int:
        raise _DoctypeRefused

    def start(tag: str, attrs: dict[str, str]) -> None:
        if len(elements) >= MAX_URDF_ELEMENTS:
            raise RobotError(f"{source}:{parser.CurrentLineNumber}: expected at most "
                             f"{MAX_URDF_ELEMENTS} XML elements")
        elements.append((tag, attrs, parser.CurrentLineNumber, tuple(stack)))
        stack.append(tag)

    def end(tag: str) -> None:
        stack.pop()

    parser.StartDoctypeDeclHandler = refuse  # type: ignore[assignment]
    parser.EntityDeclHandler = refuse  # type: ignore[assignment]
    parser.ExternalEntityRefHandler = refuse
    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        parser.Parse(data, True)
    except _DoctypeRefused:
        return [], [f"{source}:{parser.CurrentLineNumber}: (document): expected no <!DOCTYPE> "
                    "or <!ENTITY> declarations (entity expansion is refused)"]
    except xml.parsers.expat.ExpatError as exc:
        return [], [f"{source}:{exc.lineno}: (document): expected well-formed XML "
                    f"({xml.parsers.expat.errors.messages.get(exc.code, str(exc))})"]
    except RecursionError:
        return [], [f"{source}:1: (document): expected XML nested less deeply"]
    return elements, []


def _floats(text: str | None, count: int) -> list[float] | None:
    if text is None:
        return None
    try:
        values = [float(v) for v in text.split()]
    except ValueError:
        return None
    return values if len(values) == count and all(math.isfinite(v) for v in values) else None


def _check_inertial(attrs_of: dict[str, dict[str, str]], where: str) -> str | None:
    mass_text = attrs_of.get("mass", {}).get("value")
    try:
        mass = float(mass_text) if mass_text is not None else math.nan
    except ValueError:
        mass = math.nan
    if not (math.isfinite(mass) and mass > 0):
        return f"{where}.mass: expected a positive finite mass [kg], got {mass_text!r}"
    inertia = attrs_of.get("inertia")
    if inertia is None:
        return f"{where}.inertia: missing (expected ixx, ixy, ixz, iyy, iyz, izz)"
    try:
        ixx, ixy, ixz, iyy, iyz, izz = (float(inertia.get(k, "0"))
                                        for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"))
    except ValueError:
        return f"{where}.inertia: expected numbers, got {inertia}"
    tensor = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    if not np.all(np.isfinite(tensor)):
        return f"{where}.inertia: expected finite moments, got {inertia}"
    moments = np.linalg.eigvalsh(tensor)
    scale = max(float(np.max(np.abs(moments))), 1e-300)
    if moments[0] <= 0 or any(moments[i] + moments[j] < moments[k] - _TENSOR_TOLERANCE * scale
                              for i, j, k in ((0, 1, 2), (0, 2, 1), (1, 2, 0))):
        return (f"{where}.inertia: expected a positive definite tensor whose principal "
                f"moments obey the triangle inequality, got {inertia}")
    return None


def check_urdf(ck: Checker, key: KeyPath, urdf: Path, folder: Path,
               frames: dict[KeyPath, str]) -> bytes:
    """Check the URDF of a robot folder; return its bytes.

    Args:
        ck: The checker of robot.yaml (frame errors are recorded there, at their key).
        key: Key path of ``urdf`` in robot.yaml.
        urdf: The URDF path.
        folder: The robot folder.
        frames: Key path in robot.yaml -> link name it must name.

    Raises:
        RobotError: With every error of the URDF (``FILE:LINE: element: expected ...``) and
            of robot.yaml's frame keys.
    """
    from stairkit.robot.loader import read_regular_file

    data = read_regular_file(urdf, MAX_URDF_BYTES, "a URDF file")
    source = str(urdf)
    elements, errors = _parse(data, source)
    links: set[str] = set()
    joints: set[str] = set()
    inertial: dict[str, dict[str, str]] = {}
    inertial_line, inertial_where = 0, ""

    def close_inertial() -> None:
        if inertial_where:
            problem = _check_inertial(inertial, inertial_where)
            if problem:
                errors.append(f"{source}:{inertial_line}: {problem}")

    current_link = "?"
    for tag, attrs, line, parents in elements:
        if tag == "link" and parents == ("robot",):
            current_link = attrs.get("name", "?")
            links.add(attrs.get("name", ""))
        elif tag == "joint" and parents == ("robot",):
            joints.add(attrs.get("name", ""))
        if tag == "inertial":
            close_inertial()
            inertial, inertial_line = {}, line
            inertial_where = f"link {current_link} inertial"
        elif parents and parents[-1] == "inertial":
            inertial[tag] = attrs
        if tag == "origin" and (_floats(attrs.get("xyz", "0 0 0"), 3) is None
                                or _floats(attrs.get("rpy", "0 0 0"), 3) is None):
            errors.append(f"{source}:{line}: origin: expected xyz and rpy of 3 finite numbers, "
                          f"got {attrs}")
        if "filename" in attrs:
            path, why = resolve_urdf_file(attrs["filename"], urdf.parent, folder)
            if path is None:
                errors.append(f"{source}:{line}: {tag}.filename: expected a file inside the "
                              f"robot folder, got {attrs['filename'][:200]!r} ({why})")
    close_inertial()
    if not errors:
        for at, name in frames.items():
            if name not in links:
                kind = "a joint" if name in joints else "not in the URDF"
                ck.error(at, f"expected a link of {urdf.name}, {name!r} is {kind}")
    if errors:
        ck_errors = [f"{source}: {e}" if not e.startswith(source) else e for e in errors]
        raise RobotError(ck_errors)
    return data

