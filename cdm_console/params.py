"""Declared, typed, ranged parameters: one mechanism for the console, the CLI, YAML presets and sessions.

A `Param` is declared once (name, unit, default, range, step, description). A `ParamSet` holds
the current values of a group of declarations, refuses out-of-range or unknown values with a
message naming the parameter and its range, and converts values from the declared unit to SI.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

#: Factor that converts a value in the given unit to SI. Units not listed are SI already.
UNIT_TO_SI: dict[str, float] = {
    "": 1.0,
    "-": 1.0,
    "mm": 1e-3,
    "m": 1.0,
    "N/mm": 1e3,
    "N/m": 1.0,
    "N": 1.0,
    "N·m": 1.0,
    "N·m/rad": 1.0,
    "N·m·s/rad": 1.0,
    "N·s/m": 1.0,
    "N·s": 1.0,
    "m/s²": 1.0,
    "mm/s": 1e-3,
    "m/s": 1.0,
    "m/rad": 1.0,
    "m/(s·rad)": 1.0,
    "deg": math.pi / 180.0,
    "rad": 1.0,
    "rad/s": 1.0,
    "deg/s": math.pi / 180.0,
    "kg": 1.0,
    "kg·m²": 1.0,
    "s": 1.0,
    "ms": 1e-3,
    "Hz": 1.0,
    "bit": 1.0,
    "x": 1.0,
}


class ParamError(ValueError):
    """A parameter name or value was refused; the message says which and why."""


@dataclass(frozen=True)
class Relation:
    """A condition between declared parameters (e.g. T_min < T_max), declared once on a `Param`.

    Every `ParamSet` holding all of `names` checks it whenever values are set: `--set`, sliders,
    robot-file presets and studies alike.
    """

    names: tuple[str, ...]
    holds: Callable[..., bool] = field(compare=False, repr=False)
    """Called with the values (declared units) of `names`, in order."""
    text: str = ""
    """The condition in words, e.g. 'T_min < T_max'."""

    def check(self, values: Mapping[str, Any], units: Mapping[str, str]) -> None:
        """Raise `ParamError` naming the condition and the values when it does not hold."""
        args = [values[name] for name in self.names]
        if not self.holds(*args):
            given = ", ".join(f"{name} = {_shown(values[name])} {units[name]}".rstrip() for name in self.names)
            raise ParamError(f"{given}: expected {self.text}")


#: Numbers as written on a command line or in a form: digits, one point, an exponent; no '1_0', no '0x10'
#: (Python's int() and float() accept both). 'inf' and 'nan' pass here and are refused as not finite.
_FLOAT_TEXT = re.compile(r"[-+]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|inf|infinity|nan)", re.IGNORECASE)
_INT_TEXT = re.compile(r"[-+]?\d+")


def _plain_number(text: str, pattern: re.Pattern[str]) -> str:
    """`text` stripped, if it is a plain number; else ValueError."""
    text = text.strip()
    if not pattern.fullmatch(text) or not text.isascii():
        raise ValueError(text)
    return text


def _shown(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


@dataclass(frozen=True)
class Param:
    """One tunable quantity, declared once with its unit, default and allowed range."""

    name: str
    """Identifier used by the CLI (`--set name=value`), YAML and sessions."""
    default: float | int | bool | str
    """Default value, in `unit`."""
    unit: str = ""
    """Unit of every value given or shown for this parameter (see `UNIT_TO_SI`)."""
    low: float | None = None
    """Smallest allowed value (inclusive), in `unit`; None for booleans and choices."""
    high: float | None = None
    """Largest allowed value (inclusive), in `unit`."""
    step: float | None = None
    """Slider step in `unit`."""
    description: str = ""
    """One line saying what the parameter does."""
    group: str = "general"
    """Panel group in the console."""
    choices: tuple[str, ...] = ()
    """Allowed values of a string parameter."""
    integer: bool = False
    """Whether the value must be an integer."""
    live: bool = True
    """Whether a change applies at the next control tick (False: on the next reset)."""
    validator: Callable[[str], None] | None = field(default=None, compare=False, repr=False)
    """Extra check of a free-text value; raises ParamError with the reason."""
    relations: tuple[Relation, ...] = field(default=(), compare=False)
    """Conditions between this parameter and others, checked by every ParamSet that holds them all."""

    def __post_init__(self) -> None:
        if self.unit not in UNIT_TO_SI:
            raise ParamError(f"parameter {self.name!r}: unknown unit {self.unit!r}")
        self.validate(self.default)

    @property
    def kind(self) -> str:
        """'bool', 'choice', 'text', 'int' or 'float'."""
        if isinstance(self.default, bool):
            return "bool"
        if self.choices:
            return "choice"
        if isinstance(self.default, str):
            return "text"
        return "int" if self.integer else "float"

    def range_text(self) -> str:
        """Human-readable allowed range, e.g. '[0, 20] N·m'."""
        if self.kind == "bool":
            return "true or false"
        if self.kind == "choice":
            return "one of " + ", ".join(self.choices)
        if self.kind == "text":
            return "text"
        return f"[{self.low:g}, {self.high:g}] {self.unit}".rstrip()

    def parse(self, text: str) -> float | int | bool | str:
        """Turn command-line or form text into a validated value."""
        kind = self.kind
        try:
            if kind == "bool":
                lowered = text.strip().lower()
                if lowered not in ("true", "false", "1", "0", "yes", "no", "on", "off"):
                    raise ValueError(text)
                value: Any = lowered in ("true", "1", "yes", "on")
            elif kind in ("choice", "text"):
                value = text.strip()
            elif kind == "int":
                value = int(_plain_number(text, _INT_TEXT))
            else:
                value = float(_plain_number(text, _FLOAT_TEXT))
        except ValueError:
            raise ParamError(f"{self.name}: {text!r} is not a valid {kind}; expected {self.range_text()}") from None
        return self.validate(value)

    def validate(self, value: Any) -> float | int | bool | str:
        """Return `value` if it is allowed, else raise `ParamError` naming the range."""
        kind = self.kind
        if kind == "bool":
            if not isinstance(value, bool):
                raise ParamError(f"{self.name}: expected true or false, got {value!r}")
            return value
        if kind == "choice":
            if value not in self.choices:
                raise ParamError(f"{self.name}: {value!r} is not {self.range_text()}")
            return str(value)
        if kind == "text":
            if not isinstance(value, str):
                raise ParamError(f"{self.name}: expected text, got {value!r}")
            if self.validator is not None:
                self.validator(value)
            return value
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ParamError(f"{self.name}: expected a number in {self.range_text()}, got {value!r}")
        if isinstance(value, int) and abs(value) > 2**63:  # math.isfinite would overflow on it
            raise ParamError(f"{self.name}: {len(str(value))}-digit integer is out of range {self.range_text()}")
        if not math.isfinite(value):
            raise ParamError(f"{self.name}: {value!r} is not finite; expected {self.range_text()}")
        if kind == "int" and int(value) != value:
            raise ParamError(f"{self.name}: expected an integer in {self.range_text()}, got {value!r}")
        if self.low is None or self.high is None:
            raise ParamError(f"parameter {self.name!r} is numeric but declares no range")
        if not (self.low <= value <= self.high):
            raise ParamError(f"{self.name} = {value:g} is out of range {self.range_text()}")
        return int(value) if kind == "int" else float(value)

    def to_si(self, value: float) -> float:
        """Convert a value in the declared unit to SI."""
        return value * UNIT_TO_SI[self.unit]

    def describe(self) -> dict[str, Any]:
        """Plain-data description (for `cdm-console params` and sessions)."""
        return {
            "name": self.name,
            "unit": self.unit,
            "default": self.default,
            "range": self.range_text(),
            "group": self.group,
            "description": self.description,
        }


Listener = Callable[[str, Any], None]


@dataclass
class ParamSet:
    """Current values of a collection of declared parameters."""

    declarations: dict[str, Param]
    values: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def of(cls, params: Iterable[Param], overrides: Mapping[str, Any] | None = None) -> ParamSet:
        """Build a set with defaults, then apply `overrides` (validated)."""
        declarations: dict[str, Param] = {}
        for p in params:
            if p.name in declarations:
                raise ParamError(f"parameter {p.name!r} declared twice")
            declarations[p.name] = p
        result = cls(declarations, {name: p.default for name, p in declarations.items()})
        for name, value in (overrides or {}).items():
            result.values[name] = result._validated(name, value)
        result.check_relations(result.values)
        return result

    def relations(self) -> list[Relation]:
        """The relations whose parameters are all in this set."""
        return [r for p in self.declarations.values() for r in p.relations
                if all(name in self.declarations for name in r.names)]

    def check_relations(self, values: Mapping[str, Any]) -> None:
        """Raise `ParamError` for the first relation `values` break."""
        units = {name: p.unit for name, p in self.declarations.items()}
        for relation in self.relations():
            relation.check(values, units)

    def __contains__(self, name: object) -> bool:
        return name in self.declarations

    def __getitem__(self, name: str) -> Any:
        """Value in the declared unit."""
        return self.values[name]

    def si(self, name: str) -> float:
        """Value converted to SI."""
        return self.declarations[name].to_si(self.values[name])

    def declaration(self, name: str) -> Param:
        """The declaration of `name`, or a `ParamError` listing the known names."""
        try:
            return self.declarations[name]
        except KeyError:
            known = ", ".join(sorted(self.declarations))
            raise ParamError(f"unknown parameter {name!r}; known: {known}") from None

    def checked(self, name: str, value: Any, pending: Mapping[str, Any] | None = None) -> Any:
        """The value `set` would store (text is parsed for numbers and flags); stores nothing.

        Relations are checked with the current values, changes still `pending`, and this one.
        """
        stored = self._validated(name, value)
        self.check_relations({**self.values, **(pending or {}), name: stored})
        return stored

    def _validated(self, name: str, value: Any) -> Any:
        decl = self.declaration(name)
        if isinstance(value, str) and decl.kind not in ("choice", "text"):
            return decl.parse(value)
        return decl.validate(value)

    def set(self, name: str, value: Any) -> Any:
        """Validate and store `value` (declared unit); returns the stored value."""
        stored = self.checked(name, value)
        self.values[name] = stored
        return stored

    def merged(self, other: ParamSet) -> ParamSet:
        """A new set holding both collections (names must not overlap)."""
        return ParamSet.of(
            [*self.declarations.values(), *other.declarations.values()],
            {**self.values, **other.values},
        )

    def as_dict(self) -> dict[str, Any]:
        """Plain copy of the values (declared units)."""
        return dict(self.values)


def file_param(field: str, *args: Any, **kwargs: Any) -> Param:
    """A `Param` whose default is the robot file's `field`: a default out of range is that field's error."""
    try:
        return Param(*args, **kwargs)
    except ParamError as exc:
        raise ParamError(f"{field}: {exc}") from None


def parse_assignments(assignments: Iterable[str]) -> dict[str, str]:
    """Split `NAME=VALUE` strings from the command line; raise `ParamError` on a malformed one."""
    result: dict[str, str] = {}
    for item in assignments:
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise ParamError(f"--set expects NAME=VALUE, got {item!r}")
        result[name.strip()] = value.strip()
    return result


def require_choice(what: str, name: str, available: Iterable[str]) -> None:
    """Raise ValueError("unknown <what> <name>; available: ...") unless `name` is one of `available`."""
    options = tuple(available)
    if name not in options:
        raise ValueError(f"unknown {what} {name!r}; available: {', '.join(options)}")
