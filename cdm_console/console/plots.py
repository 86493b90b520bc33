"""Live uPlot charts generated from the run's `PlotSpec`s, fed from the signal history.

One chart per spec, series coloured from a fixed palette, bounds and limits dashed. Every frame
the whole rolling window is sent (uPlot redraws from full arrays), thinned to `max_points`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import viser
import viser.uplot as uplot

from cdm_console.console.axis_view import AxisView, view_for
from cdm_console.console.change_marks import MARK_SCALE, NO_CHANGES, Change, mark_scale, mark_series, with_marks
from cdm_console.console.history import SignalHistory
from cdm_console.sim.simulation import PlotSpec

ChartData = tuple[tuple[np.ndarray, ...], str]
"""One chart's columns (t first, the change marks last) and its marks' legend text."""

PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2")
BOUND_RGB = "#7f3fbf"


def series_for(spec: PlotSpec, marks: str = NO_CHANGES) -> tuple[uplot.Series, ...]:
    """The x series (sim time), one styled series per signal, and the parameter-change marks."""
    labels = spec.labels if len(spec.labels) == len(spec.signals) else spec.signals
    result: list[uplot.Series] = [uplot.Series(label="t [s]")]
    for k, (name, label) in enumerate(zip(spec.signals, labels, strict=True)):
        if name in spec.dashed:
            result.append(uplot.Series(label=label, stroke=BOUND_RGB, width=1.0, dash=(6.0, 4.0)))
        else:
            result.append(uplot.Series(label=label, stroke=PALETTE[k % len(PALETTE)], width=1.5))
    return (*result, mark_series(marks))


def scales_for(view: AxisView) -> dict[str, uplot.Scale]:
    """Sim time on x, the y values (a fixed range when flat), and the change marks' own 0..1 scale."""
    y = uplot.Scale(auto=True) if view.flat is None else uplot.Scale(auto=False, range=view.flat)
    return {"x": uplot.Scale(time=False, auto=True), "y": y, MARK_SCALE: mark_scale()}


def shown_columns(columns: tuple[np.ndarray, ...], view: AxisView) -> tuple[np.ndarray, ...]:
    """t, the signals as `view` shows them, and the marks (untouched)."""
    return (columns[0], *(view.show(column) for column in columns[1:-1]), columns[-1])


class PlotPanel:
    """The live charts of one run, placed in the GUI container active at creation."""

    def __init__(self, gui: viser.GuiApi, specs: tuple[PlotSpec, ...], history: SignalHistory, window_s: float,
                 changes: Sequence[Change] = (), *, max_points: int = 500) -> None:
        """Charts created with the history's current window in them (never an empty chart filled later)."""
        self.specs = specs
        self._max_points = max_points
        self.handles: list[viser.GuiUplotHandle] = []
        self._marks: list[str] = []
        self.views: list[AxisView] = []
        """How each chart shows its y values (power of ten, offset, flat range)."""
        for spec, (columns, marks) in zip(specs, self.collect(history, window_s, changes), strict=True):
            if not columns[0].size:
                columns = tuple(np.zeros(1) for _ in range(len(spec.signals) + 2))
            view = view_for(np.concatenate(columns[1:-1]), AxisView())
            self._marks.append(marks)
            self.views.append(view)
            self.handles.append(
                gui.add_uplot(
                    shown_columns(columns, view),
                    series_for(spec, marks),
                    title=view.title(spec.title, spec.unit),
                    scales=scales_for(view),
                    # The y axis gets room for labels such as −0.002; tick marks off, as in viser's default.
                    axes=(uplot.Axis(ticks=uplot.Axis_Ticks(show=False)),
                          uplot.Axis(size=64, ticks=uplot.Axis_Ticks(show=False))),
                    padding=(12, 24, 0, 0),  # room above the plot for the top tick's label
                    height=170,
                )
            )

    def collect(self, history: SignalHistory, window_s: float,
                changes: Sequence[Change] = ()) -> list[ChartData]:
        """Copy the last `window_s` seconds of every chart's signals out of the history, with the change marks."""
        return [with_marks(history.window(spec.signals, window_s, self._max_points), changes) for spec in self.specs]

    def send(self, data: list[ChartData]) -> None:
        """Push one frame of chart data (as returned by `collect`) to the browsers."""
        for k, ((columns, marks), handle) in enumerate(zip(data, self.handles, strict=True)):
            if marks != self._marks[k]:  # a new change in the window: its legend entry names it
                handle.series = series_for(self.specs[k], marks)
                self._marks[k] = marks
            if not columns[0].size:
                continue
            view = view_for(np.concatenate(columns[1:-1]), self.views[k])
            if view != self.views[k]:  # the data left what the axis showed well: a new title and scale
                handle.title = view.title(self.specs[k].title, self.specs[k].unit)
                handle.scales = scales_for(view)
                self.views[k] = view
            handle.data = shown_columns(columns, view)

    def remove(self) -> None:
        """Remove every chart."""
        for handle in self.handles:
            handle.remove()
        self.handles.clear()
