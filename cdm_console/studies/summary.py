"""What a study found, on one screen: stable and acceptable fractions, the best run, its values."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from cdm_console.studies.spec import StudySpec


def objective_of(spec: StudySpec, rows: list[dict[str, Any]]) -> str:
    """The metric rows are ranked by: the spec's objective, else the first metric the runs report."""
    if spec.objective:
        return spec.objective
    for row in rows:
        for key in row:
            if key.startswith("metric.") and _number(row[key]):
                return key.removeprefix("metric.")
    return ""


def acceptable(spec: StudySpec, row: dict[str, Any]) -> bool:
    """Finished (not diverged or failed) and within every constraint."""
    metrics = {k.removeprefix("metric."): v for k, v in row.items() if k.startswith("metric.")}
    return row.get("status") == "ok" and all(c.holds(metrics) for c in spec.constraints)


def varied_names(spec: StudySpec) -> list[str]:
    """Parameters the study varies (grid axes, tuned gains, drawn names are taken from the rows)."""
    if spec.kind == "grid":
        return [a.name for a in spec.axes]
    if spec.kind == "tune" and spec.tuning is not None:
        return list(spec.tuning.gains)
    return []


@dataclass(frozen=True)
class Summary:
    """Counts and the best acceptable run."""

    total: int
    ok: int
    failed: int
    acceptable: int
    objective: str
    best: dict[str, Any] | None

    def lines(self, spec: StudySpec) -> list[str]:
        """The one-screen summary."""
        n = max(self.total, 1)
        out = [f"study {spec.name}: {spec.kind} of {spec.robot} / {spec.experiment} / {spec.controller}, "
               f"{self.total} runs",
               f"  stable (finished without divergence): {self.ok}/{self.total} ({100 * self.ok / n:.0f} %)",
               f"  within constraints ({', '.join(map(str, spec.constraints)) or 'none'}): "
               f"{self.acceptable}/{self.total} ({100 * self.acceptable / n:.0f} %)",
               f"  failed (diverged, invalid or raised): {self.failed}"]
        if self.best is None:
            out.append("  best: none (no run is stable, within constraints and reports the objective)")
            return out
        values = ", ".join(f"{k} = {_fmt(self.best.get('param.' + k))}" for k in varied_names(spec))
        out.append(f"  best {self.objective} = {_fmt(self.best['metric.' + self.objective])} at run "
                   f"{self.best['run']}{': ' + values if values else ''}")
        return out


def summarise(spec: StudySpec, rows: list[dict[str, Any]]) -> Summary:
    """Summary of `rows`."""
    objective = objective_of(spec, rows)
    good = [r for r in rows if acceptable(spec, r) and _number(r.get(f"metric.{objective}"))]
    best = min(good, key=lambda r: (r[f"metric.{objective}"], r["run"])) if good else None
    ok = sum(r["status"] == "ok" for r in rows)
    return Summary(len(rows), ok, len(rows) - ok, sum(acceptable(spec, r) for r in rows), objective, best)


def _number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _fmt(value: Any) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)
