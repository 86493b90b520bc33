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
from cdm_console.console.change_marks import (
    MARK_SCALE,
    MARKS_LABEL,
    NO_CHANGES,
    Change,
    mark_scale,
    mark_series,
    with_marks,
)
from cdm_console.console.history import SignalHistory
from cdm_console.console.viser_hooks import set_uplot_data
from cdm_console.sim.simulation import PlotSpec

ChartData = tuple[tuple[np.ndarray, ...], str]
"""One chart's columns (t first, the change marks last) and its marks' legend text."""

PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2")
BOUND_RGB = "#7f3fbf"


def series_for(spec: PlotSpec, marks: str = MARKS_LABEL) -> tuple[uplot.Series, ...]:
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
    if view.exponent == 0 and not view.offset:  # shown as they are: no copies
        return columns
    return (columns[0], *(view.show(column) for column in columns[1:-1]), columns[-1])


class PlotPanel:
    """The live charts of one run, in `container`.

    Settings never change in place (the marks' legend entry is fixed; the newest change is named in
    `newest`, shown above the charts). A chart whose y axis must change (a new power of ten, offset
    or flat range) is replaced by a new one at its place, never re-configured: the browser keeps a
    chart's x window *relative* to the data it drew before, and a chart re-made in place from
    new settings can come back showing a window far from its data (the time axis that once read
    0–7000 s after a drag). A new chart starts from the data it is created with.
    """

    def __init__(self, gui: viser.GuiApi, container: viser.GuiTabHandle, specs: tuple[PlotSpec, ...],
                 history: SignalHistory, window_s: float, changes: Sequence[Change] = (), *,
                 max_points: int = 500) -> None:
        """Charts created with the history's current window in them (never an empty chart filled later)."""
        self._gui = gui
        self._container = container
        self.specs = specs
        self._max_points = max_points
        self.handles: list[viser.GuiUplotHandle] = []
        self.newest = NO_CHANGES
        """The newest parameter change inside the charts' window, in words (they share one window)."""
        self.views: list[AxisView] = []
        """How each chart shows its y values (power of ten, offset, flat range)."""
        for spec, (columns, marks) in zip(specs, self.collect(history, window_s, changes), strict=True):
            if not columns[0].size:
                columns = tuple(np.zeros(1) for _ in range(len(spec.signals) + 2))
            view = view_for(np.concatenate(columns[1:-1]), AxisView())
            self.newest = marks
            self.views.append(view)
            self.handles.append(self._add(spec, columns, view))

    def _add(self, spec: PlotSpec, columns: tuple[np.ndarray, ...], view: AxisView,
             order: float | None = None) -> viser.GuiUplotHandle:
        with self._container:
            return self._gui.add_uplot(
                shown_columns(columns, view),
                series_for(spec),
                title=view.title(spec.title, spec.unit),
                scales=scales_for(view),
                # The y axis gets room for labels such as −0.002; tick marks off, as in viser's default.
                axes=(uplot.Axis(ticks=uplot.Axis_Ticks(show=False)),
                      uplot.Axis(size=64, ticks=uplot.Axis_Ticks(show=False))),
                padding=(12, 24, 0, 0),  # room above the plot for the top tick's label
                height=170,
                order=order,
            )

    def collect(self, history: SignalHistory, window_s: float,
                changes: Sequence[Change] = ()) -> list[ChartData]:
        """Copy the last `window_s` seconds of every chart's signals out of the history, with the change marks."""
        windows = history.windows([spec.signals for spec in self.specs], window_s, self._max_points)
        return [with_marks(columns, changes) for columns in windows]

    def send(self, data: list[ChartData]) -> None:
        """Push one frame of chart data (as returned by `collect`) to the browsers."""
        for k, ((columns, marks), handle) in enumerate(zip(data, self.handles, strict=True)):
            if not columns[0].size:
                continue
            self.newest = marks
            view = view_for(np.concatenate(columns[1:-1]), self.views[k])
            if view != self.views[k]:  # the data left what the y axis showed well: a new chart for it
                self.handles[k] = self._add(self.specs[k], columns, view, order=handle.order)
                handle.remove()
                self.views[k] = view
            else:
                set_uplot_data(handle, shown_columns(columns, view))

    def remove(self) -> None:
        """Remove every chart."""
        for handle in self.handles:
            handle.remove()
        self.handles.clear()
