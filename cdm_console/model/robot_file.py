"""Reading robot files (`robots/<name>/robot.yaml`) and the project's other YAML inputs.

Every read is bounded and every failure is one line naming the file (`RobotFileError`, or the
caller's error class). `load_validated` checks a robot file against its schema (`robot_schema`)
and stores the validated, SI-converted data by the file's bytes (`derived_store`): a run of an
unchanged file loads it without importing pydantic or YAML.
"""

from __future__ import annotations

import importlib
import marshal
from pathlib import Path
from typing import Any

import numpy as np

from cdm_console.model.derived_store import derived

#: Largest file read (a robot file is a few kB; anything far bigger is not one).
MAX_FILE_BYTES = 1_000_000


class RobotFileError(ValueError):
    """A robot file was refused; the message names the file, the field and what was expected."""


def read_bounded(path: Path, error: type[ValueError] = RobotFileError) -> bytes:
    """The bytes of the regular file at `path`, at most `MAX_FILE_BYTES`; else one `error` line naming it."""
    if path.is_dir():
        raise error(f"{path}: is a folder; expected a YAML file")
    if path.exists() and not path.is_file():  # a device or a pipe: reading could block or never end
        raise error(f"{path}: not a regular file; expected a YAML file")
    try:
        with path.open("rb") as handle:
            raw = handle.read(MAX_FILE_BYTES + 1)  # bounded: the file may grow while it is read
    except FileNotFoundError:
        raise error(f"{path}: file not found") from None
    except OSError as exc:
        raise error(f"{path}: cannot be read ({exc.strerror or exc})") from None
    if len(raw) > MAX_FILE_BYTES:
        raise error(f"{path}: more than {MAX_FILE_BYTES} bytes; a file of this kind is smaller")
    return raw


def _parse(raw: bytes, path: Path, error: type[ValueError]) -> dict[str, Any]:
    """The mapping the UTF-8 YAML `raw` holds, by the project's YAML rules (`yaml_rules`)."""
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise error(f"{path}: not UTF-8 text (byte {exc.start}: {raw[exc.start:exc.start + 1]!r})") from None
    from cdm_console.model.yaml_rules import parse_document  # PyYAML only where a file is parsed

    return parse_document(text, path, error)


def load_yaml(path: Path, error: type[ValueError] = RobotFileError) -> dict[str, Any]:
    """Read and parse a robot file (or another of the project's YAML inputs: uncertainty, study spec,
    calibration record) with the robot-file rules; every failure is a one-line `error` naming the file."""
    return _parse(read_bounded(path, error), path, error)


def load_validated(path: Path, schema: str) -> dict[str, Any]:
    """The robot file at `path` validated against `schema` ('module:Class', a `robot_schema.Section` in
    cdm_console.model): plain data, quantities in SI. Stored by the file's bytes, so an unchanged file
    is parsed and validated once; a refused file stores nothing and is refused on every run."""
    raw = read_bounded(path)
    arrays = derived("robot-file", (schema, raw), lambda: {"data": _validated_now(raw, path, schema)})
    return marshal.loads(arrays["data"].tobytes())


def _validated_now(raw: bytes, path: Path, schema: str) -> np.ndarray:
    """Parse and validate `raw` (refusals name `path`); the plain result as marshal bytes in an array."""
    return np.frombuffer(marshal.dumps(validated(_parse(raw, path, RobotFileError), schema, path)), dtype=np.uint8)


def validated(data: dict[str, Any], schema: str, path: Path) -> dict[str, Any]:
    """The parsed robot file `data` checked against `schema` ('module:Class'); one `RobotFileError` naming
    `path` and the field otherwise."""
    from cdm_console.model.robot_schema import validate  # pydantic only where a file is validated

    module, name = schema.split(":")
    return validate(data, getattr(importlib.import_module(module), name), path)
