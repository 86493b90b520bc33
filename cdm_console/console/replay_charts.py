"""Charts of a replayed session: one uPlot per plot the run offered, up to the replay position.

The series are the signals the console plotted live, as the session's frames kept them; an
overlaid second session adds its own series, dashed, on the same time since start. The
session's live parameter changes are marked as on the live charts.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import viser
import viser.uplot as uplot

from cdm_console.console.change_marks import MARK_SCALE, NO_CHANGES, mark_scale, with_marks
from cdm_console.console.plots import series_for
from cdm_console.sessions.replay import frame_series
from cdm_console.sessions.session import Session
from cdm_console.sim.simulation import PlotSpec


def spec_from_meta(raw: dict[str, Any]) -> PlotSpec:
    """A `PlotSpec` as stored in session.yaml."""
    return PlotSpec(**{**raw, **{k: tuple(raw.get(k, ())) for k in ("signals", "labels", "dashed")}})


class ReplayCharts:
    """The charts of `session` (and `overlay`), placed in `container`."""

    def __init__(
        self, gui: viser.GuiApi, container: viser.GuiFolderHandle, session: Session, overlay: Session | None
    ) -> None:
        self.session = session
        self.overlay = overlay
        self.handles: list[tuple[PlotSpec, viser.GuiUplotHandle]] = []
        self.newest = NO_CHANGES
        """The newest recorded change drawn so far, in words (the marks' legend entry stays fixed: a chart
        re-configured in place can lose its x window)."""
        start = float(session.t[0]) if len(session.t) else 0.0
        self._changes = [(float(c["t"]) - start, str(c["name"]), c["value"]) for c in session.param_changes]
        for spec in (spec_from_meta(raw) for raw in session.meta.get("plot_specs") or []):
            *series, marks = series_for(spec)
            if overlay is not None:
                labels = spec.labels if len(spec.labels) == len(spec.signals) else spec.signals
                series += [
                    uplot.Series(label=f"{overlay.name}: {label}", stroke=s.get("stroke"), width=1.0, dash=(3.0, 3.0))
                    for label, s in zip(labels, series[1:], strict=True)
                ]
            series.append(marks)
            title = f"{spec.title} [{spec.unit}] — {session.name}" if spec.unit else f"{spec.title} — {session.name}"
            with container:
                handle = gui.add_uplot(
                    tuple(np.zeros(1) for _ in series),
                    tuple(series),
                    title=title,
                    scales={"x": uplot.Scale(time=False, auto=True), "y": uplot.Scale(auto=True),
                            MARK_SCALE: mark_scale()},
                    height=170,
                )
            self.handles.append((spec, handle))

    def send(self, until_s: float) -> None:
        """Show both sessions from their start to `until_s` seconds after it."""
        for spec, handle in self.handles:
            data = frame_series(self.session, spec.signals, until_s)
            if self.overlay is not None:
                other = frame_series(self.overlay, spec.signals, until_s)
                resampled = (
                    np.interp(data[0], other[0], y) if other[0].size else np.full(data[0].size, np.nan)
                    for y in other[1:]
                )
                data = (*data, *resampled)
            data, self.newest = with_marks(data, self._changes)
            if data[0].size:
                handle.data = data

    def remove(self) -> None:
        """Remove every chart."""
        for _, handle in self.handles:
            handle.remove()
        self.handles.clear()
