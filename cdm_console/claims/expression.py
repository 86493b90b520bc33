"""Claim checks: arithmetic and comparisons over metrics of named runs.

A run reference names one metric of one run: ``EXPERIMENT[NAME=VALUE, ...].CONTROLLER.METRIC``,
e.g. ``exp1[load_kg=0.7].proposed.mae_deg``; the bracket (optional) holds the run's parameter
values in their declared units (``calibration=oracle`` picks the knowledge mode; ``@SECTION.FIELD``
stands for the robot file's number there, see `cdm_console.claims.robot_values`). Around the
references a check may use numbers, ``value`` and ``paper`` (the claim's own two numbers),
``+ - * /``, comparisons (chained), ``and or not``, and ``abs min max``. Nothing else parses.
"""

from __future__ import annotations

import ast
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import yaml

_REF = re.compile(r"(?P<experiment>[A-Za-z_]\w*)(?:\[(?P<variant>[^\]]*)\])?\.(?P<controller>[A-Za-z_]\w*)"
                  r"\.(?P<metric>[A-Za-z_]\w*)")
ROBOT_VALUE = re.compile(r"@[A-Za-z_]\w*(?:\.[A-Za-z_]\w*)+")
"""A variant value naming a number of the robot file (``@sensors.joint_encoder_bits``)."""
_FUNCTIONS = {"abs": abs, "min": min, "max": max}
_NODES = (ast.Expression, ast.Compare, ast.BoolOp, ast.BinOp, ast.UnaryOp, ast.Constant, ast.Name, ast.Load,
          ast.Call, ast.And, ast.Or, ast.Not, ast.USub, ast.UAdd, ast.Add, ast.Sub, ast.Mult, ast.Div,
          ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.Eq, ast.NotEq)


class ExpressionError(ValueError):
    """A check or run reference that does not parse; the message says what was expected."""


@dataclass(frozen=True)
class RunRef:
    """One named run: experiment, controller and the parameter values that make its variant."""

    experiment: str
    controller: str
    variant: tuple[tuple[str, Any], ...] = ()

    @property
    def overrides(self) -> dict[str, Any]:
        """The variant's parameter values, without the knowledge mode."""
        return {k: v for k, v in self.variant if k != "calibration"}

    @property
    def calibration(self) -> str:
        """The knowledge mode of the run (`none` unless the variant names one)."""
        return str(dict(self.variant).get("calibration", "none"))

    def label(self) -> str:
        """``exp1[load_kg=0.7].proposed``, the way checks write it."""
        inner = ", ".join(f"{k}={_text(v)}" for k, v in self.variant)
        return f"{self.experiment}[{inner}].{self.controller}" if inner else f"{self.experiment}.{self.controller}"


@dataclass(frozen=True)
class MetricRef:
    """A metric of a named run."""

    run: RunRef
    metric: str

    def label(self) -> str:
        """``exp1[load_kg=0.7].proposed.mae_deg``."""
        return f"{self.run.label()}.{self.metric}"


@dataclass(frozen=True)
class Check:
    """A parsed check: its text, the metrics it reads and the restricted expression over them."""

    text: str
    refs: tuple[MetricRef, ...]
    code: Any

    def evaluate(self, metrics: Mapping[MetricRef, Any], names: Mapping[str, float] | None = None) -> Any:
        """The check's value given every referenced metric (and `value`/`paper` where the claim has them)."""
        scope: dict[str, Any] = {f"_ref{i}": metrics[ref] for i, ref in enumerate(self.refs)}
        scope.update(names or {})
        scope.update(_FUNCTIONS)
        return eval(self.code, {"__builtins__": {}}, scope)


def _text(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value).lower() if isinstance(value, bool) else str(value)


def parse_variant(text: str) -> tuple[tuple[str, Any], ...]:
    """``load_kg=0.7, calibration=oracle`` -> sorted (name, value) pairs; values read as YAML scalars."""
    pairs = []
    for item in (part.strip() for part in text.split(",")):
        if not item:
            continue
        name, sep, value = item.partition("=")
        if not sep or not re.fullmatch(r"[A-Za-z_]\w*", name.strip()) or not value.strip():
            raise ExpressionError(f"run variant {text!r}: expected NAME=VALUE[, NAME=VALUE...], got {item!r}")
        if value.strip().startswith("@"):
            if not ROBOT_VALUE.fullmatch(value.strip()):
                raise ExpressionError(f"run variant {text!r}: {name.strip()}: expected @SECTION.FIELD of the "
                                      f"robot file, got {value.strip()!r}")
            pairs.append((name.strip(), value.strip()))
            continue
        parsed = yaml.safe_load(value.strip())
        if not isinstance(parsed, (int, float, bool, str)):
            raise ExpressionError(f"run variant {text!r}: {name.strip()}: expected a number, true/false or a word")
        pairs.append((name.strip(), parsed))
    return tuple(sorted(pairs))


def parse_check(text: str, allowed_names: tuple[str, ...] = ()) -> Check:
    """Parse a check, refusing anything beyond the grammar of this module's docstring."""
    refs: list[MetricRef] = []

    def substitute(match: re.Match[str]) -> str:
        run = RunRef(match["experiment"], match["controller"], parse_variant(match["variant"] or ""))
        ref = MetricRef(run, match["metric"])
        if ref not in refs:
            refs.append(ref)
        return f"_ref{refs.index(ref)}"

    source = _REF.sub(substitute, text)
    try:
        tree = ast.parse(source, mode="eval")
    except SyntaxError:
        raise ExpressionError(f"check {text!r}: not an expression of run metrics, numbers and comparisons") from None
    names = {f"_ref{i}" for i in range(len(refs))} | set(allowed_names) | set(_FUNCTIONS)
    for node in ast.walk(tree):
        if not isinstance(node, _NODES):
            raise ExpressionError(f"check {text!r}: {type(node).__name__} is not allowed in a check")
        if isinstance(node, ast.Name) and node.id not in names:
            known = ", ".join(sorted(set(allowed_names) | set(_FUNCTIONS)))
            raise ExpressionError(f"check {text!r}: unknown name {node.id!r}; expected "
                                  f"EXPERIMENT[...].CONTROLLER.METRIC, a number or one of {known}")
        if isinstance(node, ast.Call) and not (isinstance(node.func, ast.Name) and node.func.id in _FUNCTIONS):
            raise ExpressionError(f"check {text!r}: only abs, min and max may be called")
        if isinstance(node, ast.Constant) and not isinstance(node.value, (int, float)):
            raise ExpressionError(f"check {text!r}: constant {node.value!r} is not a number")
    if not refs and "value" not in allowed_names:
        raise ExpressionError(f"check {text!r}: names no run metric (EXPERIMENT[...].CONTROLLER.METRIC)")
    return Check(text, tuple(refs), compile(tree, "<check>", "eval"))


def is_number(value: Any) -> bool:
    """A finite real number (metrics may be None or NaN where a run does not have them)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
