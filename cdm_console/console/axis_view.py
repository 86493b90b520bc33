"""How a chart's y values are shown so that its tick labels differ: a power of ten, an offset, a flat range.

uPlot formats y ticks with at most three decimals (its default `Intl.NumberFormat`), so ticks
0.0015 / 0.001 / 0.0005 read "0.002, 0.001, 0.001" and a signal varying by 10⁻⁶ around 0.785
reads "0.785, 0.785"; a signal flat at 0 gets uPlot's default 0–100 axis. viser sends no
JavaScript formatter, so the server shows the values instead as (value − offset) / 10ᵉ, named
in the chart's title ("θ̃ [10⁻³ deg]", "q − 0.785 [10⁻⁶ rad]"), and gives a flat signal a fixed
range around its value. A view changes only when the data leaves what it can show well (the
browser rebuilds a chart whose title or scales change), so a steady signal keeps its axes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SHOWN_SPAN = (0.1, 1e3)
"""Shown y spans (after offset and power of ten) whose ticks read well with three decimals."""
PLAIN_SPAN = 1e4
"""Values shown as they are (no scale, no offset) keep that view up to this span ("1,500 N", not "1.5 [10³ N]")."""
SHOWN_LEVEL = 1e4
"""Largest |shown value| before an offset is taken out (longer labels do not fit the axis)."""
FLAT = 1e-9
"""A window whose span is below this fraction of its level (or exactly 0) is flat."""

_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


@dataclass(frozen=True)
class AxisView:
    """Values are shown as (value − offset) / 10**exponent; `flat` is a fixed shown range, or None (auto)."""

    exponent: int = 0
    offset: float = 0.0
    flat: tuple[float, float] | None = None

    def show(self, values: np.ndarray) -> np.ndarray:
        """The values as the chart draws them."""
        return (values - self.offset) / 10.0 ** self.exponent

    def title(self, title: str, unit: str) -> str:
        """'θ̃ [10⁻³ deg]', 'q − 0.785 [rad]', or the plain 'title [unit]'; a dimensionless '-' goes with a scale."""
        name = f"{title} − {self.offset:g}" if self.offset else title
        scale = f"10{str(self.exponent).translate(_SUPERSCRIPT)}" if self.exponent else ""
        inside = " ".join(part for part in (scale, "" if scale and unit == "-" else unit) if part)
        return f"{name} [{inside}]" if inside else name


def view_for(values: np.ndarray, current: AxisView) -> AxisView:
    """The view to show `values` (a window of every signal of a chart) with: `current` while it still fits."""
    if values.size == 0:
        return current
    low, high = float(values.min()), float(values.max())
    if not (math.isfinite(low) and math.isfinite(high)):  # NaN or ±inf somewhere: the range of the finite ones
        finite = values[np.isfinite(values)]
        if finite.size == 0:
            return current
        low, high = float(finite.min()), float(finite.max())
    span, level = high - low, max(abs(low), abs(high))
    if span <= FLAT * level or span == 0.0:
        return _flat(current, low)
    current = AxisView(current.exponent, current.offset)  # auto range again
    if _fits(current, low, high):
        return current
    if _fits(AxisView(), low, high):  # the values as they are
        return AxisView()
    exponent = 3 * math.floor(math.log10(span) / 3)  # engineering steps: the shown span lies in [1, 1000)
    centre = 0.5 * (low + high)
    offset = 0.0
    if max(abs(low), abs(high)) / 10.0 ** exponent >= SHOWN_LEVEL:
        step = 10.0 ** (math.floor(math.log10(span)) + 1)
        offset = float(f"{round(centre / step) * step:.12g}")
    return AxisView(exponent, offset)


def _fits(view: AxisView, low: float, high: float) -> bool:
    scale = 10.0 ** view.exponent
    shown_low, shown_high = (low - view.offset) / scale, (high - view.offset) / scale
    widest = PLAIN_SPAN if view == AxisView() else SHOWN_SPAN[1]
    return SHOWN_SPAN[0] <= shown_high - shown_low < widest and max(abs(shown_low), abs(shown_high)) < SHOWN_LEVEL


def _flat(current: AxisView, value: float) -> AxisView:
    """A fixed range around a flat signal: ±10 % of its shown value, ±1 around 0."""
    shown = float(current.show(np.array([value]))[0])
    if abs(shown) >= SHOWN_LEVEL or (shown != 0.0 and abs(shown) < SHOWN_SPAN[0]):
        exponent = 3 * math.floor(math.log10(abs(value)) / 3)
        current, shown = AxisView(exponent), value / 10.0 ** exponent
    half = 0.1 * abs(shown) if shown else 1.0
    return AxisView(current.exponent, current.offset, (shown - half, shown + half))
