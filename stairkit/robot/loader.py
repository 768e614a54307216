"""Loading a robot folder: ``robot.yaml`` read once, with the world loader's rigour.

``robot.yaml`` goes through the same safe YAML reader as worlds
(:func:`stairkit.world.yamldoc.compose_document`: no aliases, no tags, size and depth
limits) and is validated against one key table per section (:data:`ROBOT_KEYS`), so that
every error is reported at once as ``FILE:LINE: key.path: expected ...`` in one
:class:`~stairkit.errors.RobotError`. The URDF it names is checked by
:mod:`stairkit.robot.urdf_check` (paths inside the folder, masses and inertias, sole frames
that are links). The result is the whole robot as frozen dataclasses; nothing downstream
reads ``robot.yaml`` again.
"""

from __future__ import annotations

import hashlib
import stat
from pathlib import Path
from typing import Any

from stairkit.errors import RobotError
from stairkit.robot.control_params import CONTROL_KEYS, control_params
from stairkit.robot.online_params import ONLINE_KEYS, online_section
from stairkit.robot.params import (
    GAIT_KEYS,
    MAX_MPC_HORIZON_S,
    Robot,
    gait_params,
    planner_params,
)
from stairkit.robot.urdf_check import check_urdf, inside_folder
from stairkit.world.checker import Checker
from stairkit.world.keytable import CHOICE, NUMBERS, SECTION, TEXT, Key, read_table
from stairkit.world.planner_keys import MAX_APEX_COUNT, MAX_PRIMITIVES, PLANNER_KEYS
from stairkit.world.yamldoc import KeyPath, YamlProblem, compose_document, format_path

__all__ = ["ROBOTS_DIR", "ROBOT_FORMAT", "ROBOT_KEYS", "MAX_ROBOT_FILE_BYTES", "load_robot",
           "resolve_robot_folder", "available_robots", "read_regular_file"]

#: Folder holding the bundled robots (``<repo>/robots``).
ROBOTS_DIR = Path(__file__).resolve().parents[2] / "robots"
#: The robot file format.
ROBOT_FORMAT = "stairkit.robot/1"
#: Largest ``robot.yaml`` accepted [bytes].
MAX_ROBOT_FILE_BYTES = 1_000_000

_FEET_KEYS = (
    Key("size", NUMBERS, "the sole length and width [m]", length=2, low=0.0, above=True,
        high=1.0),
    Key("left_frame", TEXT, "the URDF link at the left sole centre", default="l_sole",
        max_len=200),
    Key("right_frame", TEXT, "the URDF link at the right sole centre", default="r_sole",
        max_len=200),
)
_CAMERA_FRAME_KEYS = (
    Key("frame", TEXT, "the URDF link of the head camera", default="head_camera", max_len=200),
)

#: Every top-level key of robot.yaml with its section table.
ROBOT_KEYS = (
    Key("format", CHOICE, ROBOT_FORMAT, default=ROBOT_FORMAT, choices=(ROBOT_FORMAT,)),
    Key("name", TEXT, "the robot name", default=None, max_len=200),
    Key("description", TEXT, "free text", default="", max_len=10_000),
    Key("urdf", TEXT, "the URDF file name in the robot folder", max_len=1000),
    Key("feet", SECTION, "a mapping with size, left_frame, right_frame", table=_FEET_KEYS),
    Key("camera", SECTION, "a mapping with frame", default={}, table=_CAMERA_FRAME_KEYS),
    Key("planner", SECTION, "the planner parameters", table=PLANNER_KEYS),
    Key("gait", SECTION, "the gait parameters", table=GAIT_KEYS),
    Key("control", SECTION, "the controller parameters", default=None, table=CONTROL_KEYS),
    Key("online", SECTION, "the on-line walk parameters", default={}, table=ONLINE_KEYS),
)


def available_robots() -> list[str]:
    """Names of the bundled robots (folders of ``robots/`` holding a ``robot.yaml``)."""
    if not ROBOTS_DIR.is_dir():
        return []
    return sorted(p.name for p in ROBOTS_DIR.iterdir() if (p / "robot.yaml").is_file())


def resolve_robot_folder(name_or_path: str | Path, relative_to: Path | None = None) -> Path:
    """Find a robot folder from a bundled name or a path.

    Args:
        name_or_path: A bundled robot name (``hrp4``) or a path to a robot folder.
        relative_to: Folder against which a relative path is resolved (the world's folder).

    Returns:
        The absolute folder path.

    Raises:
        RobotError: If no such robot exists; the message lists the bundled robots.
    """
    text = str(name_or_path)
    candidates: list[Path] = []
    if "/" in text or text.startswith("."):
        path = Path(text).expanduser()
        if not path.is_absolute() and relative_to is not None:
            candidates.append((relative_to / path).resolve())
        candidates.append(path.resolve())
    elif "\0" not in text and len(text) <= 200:
        candidates.append(ROBOTS_DIR / text)
    for folder in candidates:
        try:
            if (folder / "robot.yaml").is_file():
                return folder
        except (OSError, ValueError):
            continue
    choices = ", ".join(available_robots()) or "none"
    raise RobotError(
        f"robot {text[:200]!r}: no robot folder with a robot.yaml found; bundled robots: "
        f"{choices}"
    )


def read_regular_file(path: Path, limit: int, what: str) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes.

    Special files (``/dev/zero``, FIFOs, sockets, folders) are refused before reading.

    Raises:
        RobotError: If ``path`` is not a regular file, is too large or cannot be read.
    """
    try:
        info = path.stat()
        if not stat.S_ISREG(info.st_mode):
            raise RobotError(f"{path}: expected {what} that is a regular file")
        if info.st_size > limit:
            raise RobotError(f"{path}: expected {what} of at most {limit} bytes, got "
                             f"{info.st_size}")
        with path.open("rb") as handle:
            data = handle.read(limit + 1)
    except OSError as exc:
        raise RobotError(f"{path}: cannot read {what} ({exc.strerror or exc})") from exc
    if len(data) > limit:
        raise RobotError(f"{path}: expected {what} of at most {limit} bytes")
    return data


def _document(source: Path) -> tuple[Checker, Any, bytes]:
    raw = read_regular_file(source, MAX_ROBOT_FILE_BYTES, "a robot file")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        raise RobotError([f"{source}:{line}: (document): expected UTF-8 text, got byte "
                          f"0x{raw[exc.start]:02x}"]) from exc
    try:
        doc = compose_document(text)
    except YamlProblem as problem:
        raise RobotError([f"{source}:{problem.line}: {format_path(problem.path)}: "
                          f"{problem.message}"]) from problem
    return Checker(doc, str(source), error_class=RobotError), doc.data, raw


def _cross_checks(ck: Checker, values: dict[str, Any]) -> None:
    """Constraints between keys, each reported at the key that breaks it."""
    planner, gait, control = values["planner"], values["gait"], values["control"]
    if planner is not None:
        if planner["h_min"] > planner["h_max"]:
            ck.error(("planner", "h_min"), f"expected at most h_max ({planner['h_max']:g}), "
                     f"got {planner['h_min']:g}")
        elif (planner["h_max"] - planner["h_min"]) / planner["dh"] + 1 > MAX_APEX_COUNT:
            ck.error(("planner", "dh"), f"expected at most {MAX_APEX_COUNT} apex heights "
                     f"from h_min to h_max, got dh = {planner['dh']:g}")
        prim = planner["primitives"]
        count = len(prim["x"]) * len(prim["y"]) * len(prim["theta"])
        if count > MAX_PRIMITIVES:
            ck.error(("planner", "primitives"), f"expected at most {MAX_PRIMITIVES} "
                     f"primitives (every combination of x, y, theta), got {count}")
    if gait is not None and gait["horizon"] * gait["delta"] > MAX_MPC_HORIZON_S:
        ck.error(("gait", "horizon"), f"expected horizon * delta at most "
                 f"{MAX_MPC_HORIZON_S:g} s, got {gait['horizon']} * {gait['delta']:g} s")
    if control is not None and control["physics_timestep"] > 1.0 / control["rate"]:
        ck.error(("control", "physics_timestep"), f"expected at most 1/rate "
                 f"({1.0 / control['rate']:g} s), got {control['physics_timestep']:g}")


def load_robot(name_or_path: str | Path = "hrp4", relative_to: Path | None = None) -> Robot:
    """Load a robot folder (``robot.yaml`` plus the URDF it names), every section at once.

    Args:
        name_or_path: Bundled robot name or path to a robot folder of the same layout.
        relative_to: Folder against which a relative path is resolved.

    Returns:
        The validated :class:`Robot`: planner, gait, control, online, camera and mapping
        sections as frozen dataclasses.

    Raises:
        RobotError: On a missing folder or file, or any invalid key of ``robot.yaml`` or
            the URDF; ``errors`` holds one ``FILE:LINE: key.path: expected ...`` per error.
    """
    folder = resolve_robot_folder(name_or_path, relative_to)
    source = folder / "robot.yaml"
    ck, data, raw = _document(source)
    values = read_table(ck, (), data, ROBOT_KEYS)
    if values is None:
        ck.raise_if_errors()
    assert values is not None
    _cross_checks(ck, values)
    urdf = folder / values["urdf"]
    if not inside_folder(urdf, folder):
        ck.error(("urdf",), f"expected a URDF file inside the robot folder {folder}, got "
                 f"{values['urdf']!r}")
    ck.raise_if_errors()
    feet, camera = values["feet"], values["camera"]
    frames: dict[KeyPath, str] = {("feet", "left_frame"): feet["left_frame"],
              ("feet", "right_frame"): feet["right_frame"], ("camera", "frame"): camera["frame"]}
    if values["control"] is not None:
        frames[("control", "torso_link")] = values["control"]["torso_link"]
    urdf_bytes = check_urdf(ck, ("urdf",), urdf, folder, frames)
    ck.raise_if_errors()
    size = feet["size"]
    return Robot(
        name=values["name"] or folder.name,
        folder=folder,
        urdf_path=urdf.resolve(),
        foot_size=(size[0], size[1]),
        left_sole_frame=feet["left_frame"],
        right_sole_frame=feet["right_frame"],
        camera_frame=camera["frame"],
        planner=planner_params(values["planner"]),
        gait=gait_params(values["gait"]),
        control=None if values["control"] is None else control_params(values["control"]),
        online=online_section(values["online"]),
        sha256=hashlib.sha256(raw + b"\0" + urdf_bytes).hexdigest(),
    )
