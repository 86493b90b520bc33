"""Compare two sessions: what was set up differently, how the metrics differ, where the signals part.

Signals are compared on the time since each recording began, over the span both cover, with b
resampled onto a's rows (see `overlay.aligned`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from cdm_console.sessions.overlay import aligned, common_columns
from cdm_console.sessions.session import Session

#: Metadata fields that describe a run's setup.
SETUP_KEYS = ("robot", "controller", "experiment", "calibration", "seed", "control_dt")


@dataclass(frozen=True)
class SignalDiff:
    """How far one column of b lies from a's over the common span."""

    column: str
    unit: str
    max_abs: float
    rms: float


@dataclass(frozen=True)
class Comparison:
    """The differences between sessions a and b."""

    a: str
    b: str
    setup: list[tuple[str, Any, Any]]
    """Setup fields whose values differ: (field, a's, b's)."""
    params: list[tuple[str, Any, Any]]
    """Parameters whose starting values differ (a parameter only one declares shows None)."""
    changes: tuple[int, int]
    """Number of live parameter changes in a and in b."""
    metrics: list[tuple[str, Any, Any]]
    """Every metric of either session: (name, a's, b's); None where a session has none."""
    span_s: float
    signals: list[SignalDiff]


def _differing(a: dict[str, Any], b: dict[str, Any], keys: list[str] | tuple[str, ...]) -> list[tuple[str, Any, Any]]:
    return [(k, a.get(k), b.get(k)) for k in keys if a.get(k) != b.get(k)]


def compare(a: Session, b: Session) -> Comparison:
    """Everything that differs between a and b."""
    a, b = a.require_rows("compare"), b.require_rows("compare")
    param_names = list(dict.fromkeys([*a.params, *b.params]))
    metrics_a, metrics_b = a.meta.get("metrics") or {}, b.meta.get("metrics") or {}
    metric_names = list(dict.fromkeys([*metrics_a, *metrics_b]))
    signals = []
    span = 0.0
    for column in common_columns(a, b):
        t, ya, yb = aligned(a, b, column)
        if not len(t):
            continue
        span = float(t[-1])
        diff = ya - yb
        signals.append(
            SignalDiff(column, a.unit(column), float(np.max(np.abs(diff))), float(np.sqrt(np.mean(diff**2))))
        )
    return Comparison(
        a=a.name,
        b=b.name,
        setup=_differing(a.meta, b.meta, SETUP_KEYS),
        params=_differing(a.params, b.params, param_names),
        changes=(len(a.param_changes), len(b.param_changes)),
        metrics=[(m, metrics_a.get(m), metrics_b.get(m)) for m in metric_names],
        span_s=span,
        signals=signals,
    )


def _fmt(value: Any) -> str:
    if value is None:
        return "—"
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):
        return "[" + ", ".join(_fmt(v) for v in value) + "]"
    return str(value)


def format_comparison(c: Comparison) -> str:
    """The comparison as a plain-text report for the terminal."""
    lines = [f"compare {c.a} (a) with {c.b} (b)"]
    lines.append("setup: identical" if not c.setup else "setup differs:")
    lines += [f"  {k}: {_fmt(va)} -> {_fmt(vb)}" for k, va, vb in c.setup]
    lines.append("parameters: identical" if not c.params else "parameters differ:")
    lines += [f"  {k}: {_fmt(va)} -> {_fmt(vb)}" for k, va, vb in c.params]
    lines.append(f"live changes: a {c.changes[0]}, b {c.changes[1]}")
    if c.metrics:
        width = max(len(m) for m, _, _ in c.metrics)
        lines.append(f"metrics:  {'':{width}}  {'a':>12}  {'b':>12}  {'b - a':>12}")
        for name, va, vb in c.metrics:
            delta = vb - va if isinstance(va, (int, float)) and isinstance(vb, (int, float)) else None
            lines.append(f"  {name:{width}}  {_fmt(va):>12}  {_fmt(vb):>12}  {_fmt(delta):>12}")
    else:
        lines.append("metrics: none recorded (incomplete sessions)")
    lines.append(f"signals over the common {c.span_s:.3f} s (max |a - b|, rms):")
    width = max((len(s.column) for s in c.signals), default=0)
    lines += [f"  {s.column:{width}}  {s.max_abs:12.6g}  {s.rms:12.6g}  {s.unit}" for s in c.signals]
    return "\n".join(lines)
