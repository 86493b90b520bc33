"""Parameter-change marks on a chart: a vertical line at each change's sim time, named in the legend.

uPlot draws aligned columns only, so a mark is one extra series on its own fixed 0..1 scale:
0 everywhere, and three rows at the change's time (0, 1, 0) — a full-height spike. The other
series repeat their neighbouring sample on those rows, so their lines are unchanged. The same
function marks the live charts (the run's `param_changes`) and the replay charts (a session's).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import viser.uplot as uplot

from cdm_console.console.labels import label_of

MARK_RGB = "#495057"
MARK_SCALE = "marks"
NO_CHANGES = "parameter changes: none shown"
MARKS_LABEL = "parameter changes"
"""The live charts' legend entry for the marks (fixed: the newest change is named above the charts)."""

Change = tuple[float, str, Any]
"""(sim time, parameter, new value), as a run's or a session's `param_changes` lists them."""


def mark_series(label: str = NO_CHANGES) -> uplot.Series:
    """The series that draws the marks (its legend entry names the newest change shown)."""
    return uplot.Series(label=label, stroke=MARK_RGB, width=1.0, dash=(3.0, 3.0), scale=MARK_SCALE,
                        points=uplot.Series_Points(show=False))


def mark_scale() -> uplot.Scale:
    """The marks' own scale: fixed 0..1, the chart's full height."""
    return uplot.Scale(auto=False, range=(0.0, 1.0))


def change_text(change: Change) -> str:
    """'K₂ — cable-loop velocity gain → 0 at 3.20 s'."""
    t, name, value = change
    shown = f"{value:g}" if isinstance(value, float) else str(value)
    return f"{label_of(name) or name} → {shown} at {t:.2f} s"


def with_marks(columns: tuple[np.ndarray, ...], changes: Sequence[Change]) -> tuple[tuple[np.ndarray, ...], str]:
    """`columns` (t first) with a mark column added; and the legend text naming the newest change shown."""
    t = columns[0]
    if t.size == 0:
        return (*columns, np.zeros(0)), NO_CHANGES
    shown = [c for c in changes if t[0] <= c[0] <= t[-1]]
    if not shown:
        return (*columns, np.zeros(t.size)), NO_CHANGES
    at = np.array([c[0] for c in shown])
    rows = np.searchsorted(t, at, side="right")  # insert after the samples at or before each change
    source = np.clip(rows - 1, 0, t.size - 1)  # the row whose values the mark rows repeat
    insert_at = np.repeat(rows, 3)
    marked = [np.insert(t, insert_at, np.repeat(at, 3))]
    marked += [np.insert(column, insert_at, np.repeat(column[source], 3)) for column in columns[1:]]
    spike = np.tile([0.0, 1.0, 0.0], len(shown))
    marked.append(np.insert(np.zeros(t.size), insert_at, spike))
    newest = change_text(shown[-1]) + (f" (+{len(shown) - 1} earlier)" if len(shown) > 1 else "")
    return tuple(marked), newest
