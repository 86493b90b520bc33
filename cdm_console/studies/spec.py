"""A study's declaration: the base run and its grid axes, Monte-Carlo draws or tuning problem.

The spec is plain data (YAML on disk, flags on the command line). `validate_spec` checks it against
the kit's declared parameters before anything runs: unknown names, out-of-range or empty axes, a
budget of 0 and bad names are refused with one line saying which field and what was expected.
"""

from __future__ import annotations

import math
import operator
import re
from dataclasses import asdict, dataclass, field
from typing import Annotated, Any

import numpy as np
from pydantic import Field

from cdm_console.model.robot_schema import ParamValue, Section, validate
from cdm_console.params import ParamError, ParamSet
from cdm_console.registry import get_kit
from cdm_console.sessions.store import validate_name

KINDS = ("grid", "mc", "tune")
#: Most runs one study may ask for (grid cells, draws or a tuning budget): its rows are held in memory and
#: rewritten at each row, and 1e5 runs is already days on one machine. A larger count is a typo, refused.
MAX_RUNS = 100_000
#: Comparison operators a constraint may use.
OPERATORS = {"<=": operator.le, ">=": operator.ge, "==": operator.eq, "<": operator.lt, ">": operator.gt}
_CONSTRAINT_RE = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_.]*)\s*(<=|>=|==|<|>)\s*(\S+)\s*$")


class StudyError(ValueError):
    """A study spec, name or result folder was refused; the message says which field and why."""


@dataclass(frozen=True)
class Constraint:
    """`metric OP bound`, e.g. `tau_exceed_s == 0`: what a run must meet to count as acceptable."""

    metric: str
    op: str
    bound: float

    @classmethod
    def parse(cls, text: str) -> Constraint:
        """Parse 'metric OP number'."""
        match = _CONSTRAINT_RE.match(str(text))
        try:
            bound = float(match.group(3)) if match else math.nan
        except ValueError:
            bound = math.nan
        if not match or not math.isfinite(bound):
            raise StudyError(f"constraint {text!r}: expected METRIC OP NUMBER with OP one of {', '.join(OPERATORS)}")
        return cls(match.group(1), match.group(2), bound)

    def holds(self, metrics: dict[str, Any]) -> bool:
        """Whether the run's metrics meet the constraint (a missing or non-numeric metric does not)."""
        return self.violation(metrics) == 0.0

    def violation(self, metrics: dict[str, Any]) -> float:
        """0 where the constraint holds, else how far the metric is from its bound (inf if missing)."""
        value = metrics.get(self.metric)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            return math.inf
        if OPERATORS[self.op](value, self.bound):
            return 0.0
        return max(abs(value - self.bound), 1e-12)

    def __str__(self) -> str:
        return f"{self.metric} {self.op} {self.bound:g}"


@dataclass(frozen=True)
class Axis:
    """One grid axis: a declared parameter and the values it takes (declared unit)."""

    name: str
    values: tuple[Any, ...]


@dataclass(frozen=True)
class Tuning:
    """Minimise the study's objective over `gains` (name -> (low, high)) within `budget` runs."""

    gains: dict[str, tuple[float, float]]
    budget: int
    batch: int = 8
    """Runs asked of the optimiser at a time; fixed by the spec (not the worker count) so results repeat."""


@dataclass(frozen=True)
class StudySpec:
    """Everything that decides a study's rows."""

    name: str
    kind: str
    robot: str
    experiment: str
    controller: str
    calibration: str = "none"
    base: dict[str, Any] = field(default_factory=dict)
    axes: tuple[Axis, ...] = ()
    draws: int = 0
    seed: int = 0
    tuning: Tuning | None = None
    constraints: tuple[Constraint, ...] = ()
    objective: str = ""
    """Metric to minimise (tuning) or rank by (best cell); empty: the run's first metric."""
    sessions: bool = False
    """Also record each run's session (in the study folder's `sessions/`)."""

    def to_dict(self) -> dict[str, Any]:
        """Plain data for spec.yaml."""
        data = asdict(self)
        data["axes"] = {a.name: list(a.values) for a in self.axes}
        data["constraints"] = [str(c) for c in self.constraints]
        if self.tuning is not None:
            data["tuning"]["gains"] = {k: list(v) for k, v in self.tuning.gains.items()}
        return data


def parse_axis(text: str, where: str = "--vary") -> tuple[str, list[Any]]:
    """`NAME=START:STOP:COUNT` (linspace), `NAME=log:START:STOP:COUNT` (logspace) or `NAME=V1,V2,...`."""
    name, sep, body = str(text).partition("=")
    if not sep or not name.strip():
        raise StudyError(f"{where} {text!r}: expected NAME=START:STOP:COUNT, NAME=log:START:STOP:COUNT or NAME=V1,V2")
    return name.strip(), axis_values(body.strip(), f"{where} {name.strip()}")


def axis_values(body: str | list[Any], where: str) -> list[Any]:
    """The values an axis description stands for (YAML lists are taken as they are)."""
    if isinstance(body, list):
        values = list(body)
    elif ":" in body:
        parts = body.split(":")
        spacing = np.linspace
        if parts[0] == "log":
            spacing, parts = np.logspace, parts[1:]
        try:
            start, stop, count = float(parts[0]), float(parts[1]), int(parts[2])
            if len(parts) != 3:
                raise ValueError
        except (ValueError, IndexError):
            raise StudyError(f"{where}: {body!r} is not START:STOP:COUNT") from None
        if spacing is np.logspace:
            if start <= 0 or stop <= 0:
                raise StudyError(f"{where}: log:{parts[0]}:{parts[1]} needs positive ends")
            start, stop = math.log10(start), math.log10(stop)
        if count > MAX_RUNS:
            raise StudyError(f"{where}: COUNT {count} is more than a study may run ({MAX_RUNS})")
        values = [float(v) for v in spacing(start, stop, count)] if count > 0 else []
    else:
        values = [v.strip() for v in body.split(",") if v.strip()]
    if not values:
        raise StudyError(f"{where}: empty range (no values)")
    return values


def check_name(name: str) -> str:
    """A study name that is a safe folder name, else StudyError."""
    try:
        return validate_name(name, "study")
    except ValueError as exc:
        raise StudyError(str(exc)) from None


def declared_set(spec: StudySpec) -> ParamSet:
    """The base run's declared parameters, once its `base` values and their relations are checked.

    A grid point or draw that breaks a relation is not refused here: it is that run's row, status
    'invalid' with the relation as its reason, and costs no simulation.
    """
    kit = get_kit(spec.robot)
    params = ParamSet.of(kit.declared_params(spec.experiment, spec.controller))
    values = dict(params.values)
    for name, value in spec.base.items():
        values[name] = _checked(params, name, value, f"base.{name}")
    try:
        params.check_relations(values)  # the declared relations (e.g. T_min < T_max) of the base run
    except ParamError as exc:
        raise StudyError(f"base: {exc}") from None
    return params


def _checked(params: ParamSet, name: str, value: Any, where: str) -> Any:
    try:
        return params.checked(name, value)
    except ParamError as exc:
        raise StudyError(f"{where}: {exc}") from None


def validated(spec: StudySpec) -> StudySpec:
    """The spec with axis values and base values parsed and checked; StudyError on the first problem."""
    check_name(spec.name)
    if spec.kind not in KINDS:
        raise StudyError(f"kind: {spec.kind!r} is not one of {', '.join(KINDS)}")
    params = declared_set(spec)
    base = {name: _checked(params, name, value, f"base.{name}") for name, value in spec.base.items()}
    axes = []
    if spec.kind == "grid":
        if not 1 <= len(spec.axes) <= 3:
            raise StudyError(f"axes: a grid varies 1 to 3 parameters, got {len(spec.axes)}")
        for axis in spec.axes:
            values = tuple(_checked(params, axis.name, v, f"axes.{axis.name}") for v in axis.values)
            if not values:
                raise StudyError(f"axes.{axis.name}: empty range (no values)")
            if len(set(values)) != len(values):
                raise StudyError(f"axes.{axis.name}: repeated values {list(values)}")
            axes.append(Axis(axis.name, values))
        if len({a.name for a in axes}) != len(axes):
            raise StudyError("axes: a parameter is varied twice")
        if math.prod(len(a.values) for a in axes) > MAX_RUNS:
            raise StudyError(f"axes: {math.prod(len(a.values) for a in axes)} cells; a study runs at most {MAX_RUNS}")
    if spec.kind == "mc" and spec.draws < 1:
        raise StudyError(f"draws: expected at least 1 draw, got {spec.draws}")
    if spec.kind == "mc" and spec.draws > MAX_RUNS:
        raise StudyError(f"draws: expected at most {MAX_RUNS} draws, got {spec.draws}")
    if spec.kind == "tune":
        if not spec.objective:
            raise StudyError("objective: a tuning study needs a metric to minimise (--objective NAME)")
        _check_tuning(spec.tuning, params)
    return StudySpec(**{**spec.__dict__, "base": base, "axes": tuple(axes)})


def _check_tuning(tuning: Tuning | None, params: ParamSet) -> None:
    if tuning is None:
        raise StudyError("tuning: a tuning study needs gains and a budget")
    if tuning.budget < 1:
        raise StudyError(f"budget: expected at least 1 run, got {tuning.budget}")
    if tuning.budget > MAX_RUNS:
        raise StudyError(f"budget: expected at most {MAX_RUNS} runs, got {tuning.budget}")
    if tuning.batch < 1:
        raise StudyError(f"batch: expected at least 1 run per batch, got {tuning.batch}")
    if not tuning.gains:
        raise StudyError("gains: name at least one gain to tune (NAME=LOW:HIGH)")
    for name, (low, high) in tuning.gains.items():
        try:
            decl = params.declaration(name)
        except ParamError as exc:
            raise StudyError(f"gains.{name}: {exc}") from None
        if decl.kind != "float":
            raise StudyError(f"gains.{name}: only real-valued parameters can be tuned (it is {decl.kind})")
        _checked(params, name, low, f"gains.{name}")
        _checked(params, name, high, f"gains.{name}")
        if not low < high:
            raise StudyError(f"gains.{name}: empty range {low:g}:{high:g} (expected LOW < HIGH)")


def parse_gain(text: str) -> tuple[str, tuple[float, float]]:
    """`NAME=LOW:HIGH` of a tuned gain."""
    name, sep, body = str(text).partition("=")
    parts = body.split(":")
    try:
        if not sep or len(parts) != 2 or not name.strip():
            raise ValueError
        return name.strip(), (float(parts[0]), float(parts[1]))
    except ValueError:
        raise StudyError(f"--gain {text!r}: expected NAME=LOW:HIGH") from None


class TuningFile(Section):
    """The `tuning` mapping of a spec file."""

    gains: dict[str, Annotated[list[float], Field(min_length=2, max_length=2)]] = Field(
        description="gain -> [LOW, HIGH]")
    budget: int
    batch: int = 8


class SpecFile(Section):
    """A study spec as plain data (a YAML file, spec.yaml or the flags): types checked, unknown keys refused."""

    name: str
    kind: str
    robot: str
    experiment: str | None = None
    controller: str | None = None
    calibration: str = "none"
    base: dict[str, ParamValue] | None = None
    axes: dict[str, list[ParamValue] | str] | None = None
    draws: int = 0
    seed: int = 0
    tuning: TuningFile | None = None
    constraints: list[str] | None = None
    objective: str | None = None
    sessions: bool = False


def spec_from_dict(data: dict[str, Any], where: str = "spec") -> StudySpec:
    """A spec from YAML data (not yet validated against the kit)."""
    if not isinstance(data, dict):
        raise StudyError(f"{where}: expected a mapping of study fields")
    data = validate(data, SpecFile, where, StudyError)
    try:
        kit = get_kit(str(data["robot"]))
    except ValueError as exc:
        raise StudyError(f"{where}: robot: {exc}") from None
    axes = tuple(Axis(str(k), tuple(axis_values(v if isinstance(v, list) else str(v), f"{where}: axes.{k}")))
                 for k, v in (data.get("axes") or {}).items())
    tuning = data["tuning"] and Tuning(gains={k: (v[0], v[1]) for k, v in data["tuning"]["gains"].items()},
                                       budget=data["tuning"]["budget"], batch=data["tuning"]["batch"])
    return StudySpec(
        name=str(data["name"]), kind=str(data["kind"]), robot=kit.name,
        experiment=str(data.get("experiment") or kit.default_experiment),
        controller=str(data.get("controller") or kit.default_controller),
        calibration=str(data.get("calibration", "none")), base=dict(data.get("base") or {}), axes=axes,
        draws=int(data.get("draws", 0)), seed=int(data.get("seed", 0)), tuning=tuning,
        constraints=tuple(Constraint.parse(c) for c in data.get("constraints") or ()),
        objective=str(data.get("objective") or ""), sessions=bool(data.get("sessions", False)),
    )
