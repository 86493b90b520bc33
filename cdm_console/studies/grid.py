"""A grid study's rows arranged on its axes: the objective, what failed and where each paper's conditions hold.

Shared by the HTML report and the console's Studies tab, so both draw the same picture.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from cdm_console.studies.spec import StudySpec
from cdm_console.studies.summary import acceptable


@dataclass(frozen=True)
class GridView:
    """2-D arrays indexed [y, x] (a 1-D grid has one row); `None` cells have no row yet."""

    x_name: str
    x_values: tuple[Any, ...]
    y_name: str
    y_values: tuple[Any, ...]
    objective: np.ndarray
    """The objective's value (nan where the run failed or has not finished)."""
    status: np.ndarray
    """'' (not run yet), 'ok', 'diverged', 'invalid', 'error'."""
    acceptable: np.ndarray
    """Finished and within every constraint."""
    conditions: dict[str, np.ndarray]
    """Equation -> where the paper's sufficient condition holds (False where unknown)."""
    runs: np.ndarray
    """The run number of each cell."""


def grid_view(spec: StudySpec, rows: list[dict[str, Any]], objective: str,
              fixed: dict[str, Any] | None = None) -> GridView:
    """Arrange `rows` of a 1-3 axis grid; a third axis is held at `fixed[name]` (default: its first value)."""
    axes = spec.axes
    x = axes[0]
    y = axes[1] if len(axes) > 1 else None
    shape = (len(y.values) if y else 1, len(x.values))
    stride = [math.prod(len(a.values) for a in axes[i + 1:]) for i in range(len(axes))]
    third = 0
    if len(axes) == 3:
        wanted = (fixed or {}).get(axes[2].name, axes[2].values[0])
        third = axes[2].values.index(wanted)
    by_run = {r["run"]: r for r in rows}
    runs = np.zeros(shape, dtype=int)
    values = np.full(shape, np.nan)
    status = np.full(shape, "", dtype=object)
    ok = np.zeros(shape, dtype=bool)
    names = sorted({k for r in rows for k in r if k.startswith("cond.")})
    conditions = {n.removeprefix("cond."): np.zeros(shape, dtype=bool) for n in names}
    for iy in range(shape[0]):
        for ix in range(shape[1]):
            run = ix * stride[0] + (iy * stride[1] if y else 0) + (third * stride[2] if len(axes) == 3 else 0)
            runs[iy, ix] = run
            row = by_run.get(run)
            if row is None:
                continue
            status[iy, ix] = row["status"]
            value = row.get(f"metric.{objective}")
            if row["status"] == "ok" and isinstance(value, (int, float)) and not isinstance(value, bool):
                values[iy, ix] = float(value)
            ok[iy, ix] = acceptable(spec, row)
            for n in names:
                conditions[n.removeprefix("cond.")][iy, ix] = bool(row.get(n))
    return GridView(x.name, x.values, y.name if y else "", y.values if y else (None,), values, status, ok,
                    conditions, runs)
