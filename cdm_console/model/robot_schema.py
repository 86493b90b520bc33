"""Robot-file schemas: each robot declares its file as pydantic models (`Section` subclasses;
quantities annotated with `Quantity`), so one schema names every field with its type, unit, range
and description, and can be listed (`schema_fields`) for the robot-file reference.

A physical number is written as a quantity, ``{value: 31, unit: mm, source: "Appendix"}``, and
converted to SI. Unknown, missing or duplicate keys, wrong types or units, non-physical values and
broken relations between fields are refused with one line naming the file, the field path and what
was expected (`validate`). Reading a file and its stored validation live in `robot_file`.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from types import UnionType
from typing import Annotated, Any, Union, get_args, get_origin

from pydantic import BaseModel, ConfigDict, Field, PlainValidator, ValidationError
from pydantic_core import PydanticCustomError, core_schema

from cdm_console.model.robot_file import RobotFileError
from cdm_console.params import UNIT_TO_SI

#: Units accepted for each physical dimension (the first is the SI unit), and the largest magnitude a
#: robot file may give it, in SI: a sanity bound far above any cable-driven robot, so that 1e300 is
#: refused as the typo it is instead of overflowing the plant.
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
    "acceleration": ("m/s²",),
    "strain_stiffness": ("N",),
    "strain_damping": ("N·s",),
    "gain_per_rad": ("m/(s·rad)",),
}
MAGNITUDE_LIMITS: dict[str, float] = {
    "length": 100.0, "mass": 1e4, "inertia": 1e4, "stiffness": 1e10, "force": 1e7, "torque": 1e6,
    "angle": 100.0, "angular_rate": 1e4, "rot_damping": 1e7, "rot_stiffness": 1e9, "time": 1e5,
    "frequency": 1e7, "ratio": 1e7, "count": 1e12, "lead": 1.0, "speed": 1e3, "lin_damping": 1e9,
    "acceleration": 1e3, "strain_stiffness": 1e13, "strain_damping": 1e14, "gain_per_rad": 1e4,
}


class Section(BaseModel):
    """One mapping of a robot file: every key declared, none unknown, values of their exact type."""

    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, frozen=True)


@dataclass(frozen=True)
class Quantity:
    """Annotation of a `{value, unit, source}` field: its dimension and allowed SI range.

    Used as ``Annotated[float, Quantity("length")]``; the validated field holds the SI value
    (a tuple of them when `per_item`). `maximum` is in SI, inclusive.
    """

    dimension: str
    positive: bool = True
    """Require value > 0 (masses, lengths, stiffnesses)."""
    nonnegative: bool = False
    """Require value >= 0 (damping, offsets that may be zero); wins over `positive`."""
    maximum: float | None = None
    per_item: bool = False
    """The value is a list of numbers (one per module), each checked."""
    extra_keys: tuple[str, ...] = ()
    """Further numeric keys allowed beside value (e.g. 'uncertainty'), converted with the same unit."""

    @property
    def units(self) -> tuple[str, ...]:
        """Units this field may be written in."""
        return DIMENSIONS[self.dimension]

    @property
    def limit(self) -> float:
        """Largest allowed value (SI): `maximum`, else the dimension's sanity bound."""
        return self.maximum if self.maximum is not None else MAGNITUDE_LIMITS[self.dimension]

    @property
    def signed(self) -> bool:
        """Whether negative values are allowed (then down to -limit)."""
        return not (self.positive or self.nonnegative)

    def range_text(self) -> str:
        """The allowed range in words (SI), e.g. '> 0 and <= 100 m' or '>= -100 and <= 100 m'."""
        low = f">= {-self.limit:g}" if self.signed else (">= 0" if self.nonnegative else "> 0")
        return f"{low} and <= {self.limit:g} {self.units[0]}"

    def expectation(self) -> str:
        """What a valid entry looks like, for messages and the reference."""
        value = "value: [numbers]" if self.per_item else "value"
        keys = ", ".join((value, *self.extra_keys))
        return f"{{{keys}, unit: {' or '.join(self.units)}, source}} ({self.dimension} {self.range_text()})"

    def to_si(self, entry: Any) -> Any:
        """Check one entry and return its SI value (and extra keys: a dict)."""
        if not isinstance(entry, dict) or "value" not in entry or "unit" not in entry:
            raise _error(f"expected {self.expectation()}, got {_short(entry)}")
        allowed = ("value", "unit", "source", "note", *self.extra_keys)
        extra = sorted(set(entry) - set(allowed), key=str)
        if extra:
            raise _error(f"unknown key {extra[0]!r}; allowed: {', '.join(allowed)}")
        if not isinstance(entry.get("source"), str) or not entry["source"].strip():
            raise _error(".source: every number needs a source (table, equation or 'assumption: ...')")
        unit = entry["unit"]
        if unit not in self.units:
            raise _error(f".unit: expected {' or '.join(self.units)} ({self.dimension}), got {_short(unit)}")
        value = self._number(entry["value"], unit, "value")
        if not self.extra_keys:
            return value
        out = {"value": value}
        for key in self.extra_keys:
            if key not in entry:
                raise _error(f".{key}: missing; expected a number in {unit}")
            out[key] = self._number(entry[key], unit, key)
        return out

    def _number(self, raw: Any, unit: str, key: str) -> Any:
        if self.per_item:
            if not isinstance(raw, list) or not raw:
                raise _error(f".{key}: expected a non-empty list of finite numbers, got {_short(raw)}")
            return tuple(self._one(item, unit, f"{key}[{i}]") for i, item in enumerate(raw))
        return self._one(raw, unit, key)

    def _one(self, number: Any, unit: str, key: str) -> float:
        if isinstance(number, bool) or not isinstance(number, (int, float)) or not math.isfinite(number):
            raise _error(f".{key}: expected a finite number, got {_short(number)}")
        si = float(number) * UNIT_TO_SI[unit]
        where = "" if key == "value" else f".{key}"  # the quantity itself, or its uncertainty / one item
        if self.nonnegative and si < 0:
            raise _error(f"{where}: must be >= 0 (non-physical), got {number!r} {unit}")
        if self.positive and not self.nonnegative and not si > 0:
            raise _error(f"{where}: must be > 0 (non-physical), got {number!r} {unit}")
        if not abs(si) <= self.limit:
            bound = f"within ±{self.limit:g}" if self.signed else f"<= {self.limit:g}"
            raise _error(f"{where}: must be {bound} {self.units[0]}, got {number!r} {unit}")
        return si

    def __get_pydantic_core_schema__(self, source: Any, handler: Any) -> core_schema.CoreSchema:
        return core_schema.no_info_plain_validator_function(self.to_si)

    def __get_pydantic_json_schema__(self, schema: Any, handler: Any) -> dict[str, Any]:
        return {"type": "object", "x-dimension": self.dimension, "x-units": list(self.units),
                "x-range": self.range_text(), "x-expected": self.expectation()}


def _error(message: str) -> PydanticCustomError:
    """A validation error whose text `_format` joins to the field path ('.key: ...' or ': ...')."""
    return PydanticCustomError("robot_file", "{text}", {"text": message})


def _short(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def param_value(value: Any) -> bool | int | float | str:
    """A parameter value in a preset, `set` or variant: a finite number, true/false or text."""
    if isinstance(value, bool | str) or (isinstance(value, int | float) and math.isfinite(value)):
        return value
    raise _error(f": expected a finite number, true/false or text, got {_short(value)}")


class Claim(Section):
    """One claim of the paper in a robot file's `claims` list; `cdm_console.claims.ledger` parses its
    expressions (`check`, `value`) and checks the ids are unique."""

    id: str = Field(min_length=1, description="unique within the file")
    claim: str = Field(min_length=1, description="the claim in a few words")
    where: str = Field(min_length=1, description="where the paper makes it (section, figure, table)")
    check: str = Field(min_length=1, description="expression over run metrics that decides holds / fails")
    value: str | None = Field(None, min_length=1, description="the sim's number shown for the claim (one metric)")
    paper: float | str | None = Field(None, description="the paper's number beside it")
    why: str | None = Field(None, min_length=1, description="the physical reason, where the claim fails")


ParamValue = Annotated[Any, PlainValidator(param_value)]
"""A parameter value in a robot file (checked against the parameter's declaration by the kit)."""


def relation(field: str, text: str) -> PydanticCustomError:
    """Error of a relation between fields of a section (`field` relative to the section)."""
    return _error(f".{field}: {text}")


def validate(data: Mapping[str, Any], model: type[Section], path: Path | str,
             error: type[ValueError] = RobotFileError) -> dict[str, Any]:
    """Check `data` against `model`; return plain data with quantities converted to SI floats. `path` names
    the file (or 'command line') in the one-line `error`."""
    try:
        return model.model_validate(data).model_dump()
    except ValidationError as exc:
        errors = sorted(exc.errors(), key=lambda e: e["type"] != "extra_forbidden")  # a misspelt key first
        raise error(f"{path}: {_format(errors[0], model)}") from None
    except RecursionError:
        raise error(f"{path}: nested too deeply") from None


def _format(error: Mapping[str, Any], model: type[Section]) -> str:
    """One error as 'field.path: what was expected, got what'."""
    loc = [part for part in error["loc"] if not (isinstance(part, str) and part.startswith("function-"))]
    field = _dotted(loc)
    kind = error["type"]
    if kind == "robot_file":
        text = error["ctx"]["text"]
        if not field:
            return text.lstrip(".: ")
        return f"{field}{text}" if text.startswith((".", ":")) else f"{field}: {text}"
    if kind == "missing":
        return f"{field}: missing; expected {_expected(model, loc)}"
    if kind == "extra_forbidden":
        allowed = ", ".join(_allowed(model, loc[:-1]))
        section = _dotted(loc[:-1])
        return f"{section + ': ' if section else ''}unknown key {loc[-1]!r}; allowed here: {allowed}"
    message = error["msg"].removeprefix("Value error, ")
    return f"{field or 'top level'}: {message[:1].lower()}{message[1:]}, got {_short(error.get('input'))}"


def _dotted(loc: list[Any]) -> str:
    """A field path as written in messages: 'experiments.exp1.variants[0].load_kg'."""
    return ".".join(f"[{p}]" if isinstance(p, int) else str(p) for p in loc).replace(".[", "[")


def _walk(model: Any, loc: list[Any]) -> Any:
    """The annotation reached from `model` along `loc` (a Quantity, a model, a type; None if lost)."""
    node: Any = model
    for part in loc:
        node = _unwrap(node)
        if isinstance(node, type) and issubclass(node, BaseModel):
            info = node.model_fields.get(part)
            if info is None:
                return None
            node = _annotation(info)
        elif get_origin(node) is dict:
            node = get_args(node)[1]
        elif get_origin(node) in (list, tuple) and isinstance(part, int):
            node = get_args(node)[0]
        else:
            return None
    return _unwrap(node)


def _unwrap(node: Any) -> Any:
    """`Annotated[T, Quantity]` -> the Quantity, `Annotated[T, ...]` -> T, `T | None` -> T."""
    if get_origin(node) is Annotated:
        quantity = next((m for m in node.__metadata__ if isinstance(m, Quantity)), None)
        return quantity if quantity is not None else _unwrap(get_args(node)[0])
    if get_origin(node) in (Union, UnionType):
        options = [a for a in get_args(node) if a is not type(None)]
        return _unwrap(options[0]) if len(options) == 1 else node
    return node


def _annotation(info: Any) -> Any:
    """A field's type, or its Quantity when it has one."""
    quantity = next((m for m in info.metadata if isinstance(m, Quantity)), None)
    return quantity if quantity is not None else info.annotation


def _expected(model: type[Section], loc: list[Any]) -> str:
    node = _walk(model, loc)
    if isinstance(node, Quantity):
        return node.expectation()
    if isinstance(node, type) and issubclass(node, BaseModel):
        return f"a mapping of {', '.join(node.model_fields)}"
    return getattr(node, "__name__", None) or str(node or "a value").replace("typing.", "")


def _allowed(model: type[Section], loc: list[Any]) -> list[str]:
    node = _walk(model, loc)
    if isinstance(node, type) and issubclass(node, BaseModel):
        return sorted(node.model_fields)
    return []


def schema_fields(model: type[Section], prefix: str = "") -> Iterator[dict[str, Any]]:
    """Every field of a robot-file schema: path, type, unit(s), range, required, description.

    Mappings of sections by name appear as `<name>` in the path (`experiments.<name>.title`), lists
    of sections as `[]` (`claims[].id`); this is what the robot-file reference is built from.
    """
    for name, info in model.model_fields.items():
        path = f"{prefix}{name}"
        node = _annotation(info)
        entry = {"path": path, "required": info.is_required(), "description": info.description or ""}
        if isinstance(node, Quantity):
            yield {**entry, "type": "quantity list" if node.per_item else "quantity", "dimension": node.dimension,
                   "units": node.units, "range": node.range_text()}
            continue
        inner, suffix = _unwrap(node), ""
        if get_origin(inner) is dict:
            inner, suffix = _unwrap(get_args(inner)[1]), ".<name>"
        elif get_origin(inner) is list:
            inner, suffix = _unwrap(get_args(inner)[0]), "[]"
        if isinstance(inner, type) and issubclass(inner, BaseModel):
            text = entry["description"] or (inner.__doc__ or "").strip().splitlines()[0]
            kind = {"": "section", ".<name>": "sections by name", "[]": "list of sections"}[suffix]
            yield {**entry, "description": text, "type": kind, "range": _constraint_text(info)}
            yield from schema_fields(inner, f"{path}{suffix}.")
        else:
            yield {**entry, "type": _type_name(node), "range": _constraint_text(info)}


def _type_name(node: Any) -> str:
    """'str', 'float', 'list[float] | None', ... as a reader of the reference wants it."""
    if isinstance(node, type) and get_origin(node) is None:
        return node.__name__
    text = re.sub(r"Annotated\[Any, PlainValidator\(func=<function param_value[^\]]*\)\]", "number | bool | text",
                  str(node).replace("typing.", ""))
    return re.sub(r"\b(?:[a-z_]+\.)+", "", text).replace("NoneType", "None")


def _constraint_text(info: Any) -> str:
    parts = []
    for meta in info.metadata:
        for attr, word in (("gt", ">"), ("ge", ">="), ("lt", "<"), ("le", "<="), ("min_length", "length >="),
                           ("max_length", "length <=")):
            if getattr(meta, attr, None) is not None:
                parts.append(f"{word} {getattr(meta, attr)}")
    return " and ".join(parts)
