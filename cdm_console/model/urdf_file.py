"""Reading the URDF a robot file names: every failure is one line naming the robot file and the URDF.

The XML is checked with Python's parser first, so a broken file is reported with its line and
column here instead of by the URDF parser inside Pinocchio (which writes several lines to stderr).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from typing import TYPE_CHECKING, Any

from cdm_console.model.robot_file import RobotFileError

if TYPE_CHECKING:  # imported where a model is built: a run whose identification is stored needs none
    import pinocchio as pin

#: Largest URDF read (the shipped ones are a few kB; meshes are separate files).
MAX_URDF_BYTES = 10_000_000


def read_urdf_text(urdf_path: Path, robot_file: Path) -> str:
    """The text of `urdf_path`: a regular UTF-8 file of a sensible size (checked here, not as XML)."""
    where = f"{robot_file}: urdf: {urdf_path.name}"
    if urdf_path.exists() and not urdf_path.is_file():  # a folder, a device or a pipe
        raise RobotFileError(f"{where}: not a regular file")
    try:
        with urdf_path.open("rb") as handle:
            raw = handle.read(MAX_URDF_BYTES + 1)
        if len(raw) > MAX_URDF_BYTES:
            raise RobotFileError(f"{where}: more than {MAX_URDF_BYTES} bytes; a URDF of this kind is smaller")
        text = raw.decode("utf-8")
    except FileNotFoundError:
        raise RobotFileError(f"{where}: file not found") from None
    except UnicodeDecodeError:
        raise RobotFileError(f"{where}: not UTF-8 text") from None
    except OSError as exc:
        raise RobotFileError(f"{where}: cannot be read ({exc.strerror or exc})") from None
    return text


def read_urdf_model(urdf_path: Path, robot_file: Path, joints: tuple[str, ...] = (), **options: Any) -> pin.Model:
    """The Pinocchio model of `urdf_path`, which must hold the named `joints`."""
    import pinocchio as pin

    where = f"{robot_file}: urdf: {urdf_path.name}"
    text = read_urdf_text(urdf_path, robot_file)
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        line, column = exc.position
        raise RobotFileError(f"{where}: not valid XML at line {line}, column {column + 1}") from None
    if root.tag != "robot" or not root.get("name"):
        raise RobotFileError(f"{where}: expected a <robot name=...> element at the top, got <{root.tag}>")
    try:
        model = pin.buildModelFromXML(text, **options)
    except ValueError as exc:
        raise RobotFileError(f"{where}: not a valid URDF ({' '.join(str(exc).split())})") from None
    missing = [name for name in joints if not model.existJointName(name)]
    if missing:
        raise RobotFileError(f"{where}: expected a joint named {missing[0]!r}")
    return model
