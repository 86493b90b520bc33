"""Loading and validating robot files (`robots/<name>/robot.yaml`).

A robot file is nested YAML. Physical numbers are written as quantities,
``{value: 31, unit: mm, source: "Appendix"}``, and converted to SI on load. A schema names
every allowed field; unknown keys, missing keys, wrong types or units and non-physical values
are refused with a `RobotFileError` that names the file, the field and what was expected.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from cdm_console.params import UNIT_TO_SI

#: Units accepted for each physical dimension (the first is the SI unit).
DIMENSIONS: dict[str, tuple[str, ...]] = {
    "length": ("m", "mm"),
    "mass": ("kg",),
    "inertia": ("kg·m²",),
    "stiffness": ("N/m", "N/mm"),
    "force": ("N",),
    "torque": ("N·m",),
    "angle": ("rad", "deg"),
    "angular_rate": ("rad/s", "deg/s"),
    "rot_damping": ("N·m·s/rad",),
    "rot_stiffness": ("N·m/rad",),
    "time": ("s", "ms"),
    "frequency": ("Hz",),
    "ratio": ("-",),
    "count": ("bit", "-"),
    "lead": ("m/rad",),
    "speed": ("m/s", "mm/s"),
    "lin_damping": ("N·s/m",),
}


class RobotFileError(ValueError):
    """A robot file was refused; the message names the file, the field and what was expected."""


@dataclass(frozen=True)
class Quantity:
    """Schema entry for a physical number: its dimension and the allowed range in SI."""

    dimension: str
    positive: bool = True
    """Require value > 0 (masses, lengths, stiffnesses)."""
    nonnegative: bool = False
    """Require value >= 0 (damping, offsets that may be zero)."""
    optional: bool = False


@dataclass(frozen=True)
class Scalar:
    """Schema entry for a plain YAML value (number, string, bool, list or mapping)."""

    types: tuple[type, ...]
    optional: bool = False


Schema = Mapping[str, "Quantity | Scalar | Mapping[str, Any]"]


def load_yaml(path: Path) -> dict[str, Any]:
    """Parse a YAML mapping, turning parse errors into a `RobotFileError` naming the file."""
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise RobotFileError(f"{path}: file not found") from None
    except yaml.YAMLError as exc:
        raise RobotFileError(f"{path}: not valid YAML: {exc}") from None
    if not isinstance(data, dict):
        raise RobotFileError(f"{path}: expected a mapping at the top level, got {type(data).__name__}")
    return data


def validate(data: Mapping[str, Any], schema: Schema, path: Path, prefix: str = "") -> dict[str, Any]:
    """Check `data` against `schema`; return a copy with quantities converted to SI floats."""
    where = f"{path}: " if prefix == "" else f"{path}: {prefix}"
    unknown = sorted(set(data) - set(schema))
    if unknown:
        allowed = ", ".join(sorted(schema))
        raise RobotFileError(f"{where}unknown key {unknown[0]!r}; allowed here: {allowed}")
    result: dict[str, Any] = {}
    for key, spec in schema.items():
        field = f"{prefix}{key}"
        if key not in data:
            if getattr(spec, "optional", False):
                continue
            raise RobotFileError(f"{path}: {field}: missing; expected {expectation(spec)}")
        value = data[key]
        if isinstance(spec, Quantity):
            result[key] = _quantity(value, spec, path, field)
        elif isinstance(spec, Scalar):
            if isinstance(value, bool) and bool not in spec.types:
                raise RobotFileError(f"{path}: {field}: expected {expectation(spec)}, got {value!r}")
            if not isinstance(value, spec.types):
                raise RobotFileError(f"{path}: {field}: expected {expectation(spec)}, got {value!r}")
            result[key] = value
        else:
            if not isinstance(value, dict):
                raise RobotFileError(f"{path}: {field}: expected a mapping, got {value!r}")
            result[key] = validate(value, spec, path, prefix=f"{field}.")
    return result


def expectation(spec: Any) -> str:
    """What a schema entry accepts, in words (for refusals and the robot-file reference)."""
    if isinstance(spec, Quantity):
        units = " or ".join(DIMENSIONS[spec.dimension])
        sign = " > 0" if spec.positive else (" >= 0" if spec.nonnegative else "")
        return f"{{value, unit: {units}, source}} ({spec.dimension}{sign})"
    if isinstance(spec, Scalar):
        return " or ".join(t.__name__ for t in spec.types)
    return "a mapping"


def _quantity(value: Any, spec: Quantity, path: Path, field: str) -> float:
    expected = expectation(spec)
    if not isinstance(value, dict) or "value" not in value or "unit" not in value:
        raise RobotFileError(f"{path}: {field}: expected {expected}, got {value!r}")
    extra = sorted(set(value) - {"value", "unit", "source", "note"})
    if extra:
        raise RobotFileError(f"{path}: {field}: unknown key {extra[0]!r}; allowed: value, unit, source, note")
    number, unit = value["value"], value["unit"]
    if isinstance(number, bool) or not isinstance(number, (int, float)) or not math.isfinite(number):
        raise RobotFileError(f"{path}: {field}.value: expected a finite number, got {number!r}")
    if unit not in DIMENSIONS[spec.dimension]:
        units = " or ".join(DIMENSIONS[spec.dimension])
        raise RobotFileError(f"{path}: {field}.unit: expected {units} ({spec.dimension}), got {unit!r}")
    si = float(number) * UNIT_TO_SI[unit]
    if spec.positive and not si > 0:
        raise RobotFileError(f"{path}: {field}: must be > 0 (non-physical), got {number!r} {unit}")
    if spec.nonnegative and si < 0:
        raise RobotFileError(f"{path}: {field}: must be >= 0 (non-physical), got {number!r} {unit}")
    return si
