"""The Live plots window: the run's uPlot charts and the rolling-window setting."""

from __future__ import annotations

from collections.abc import Sequence

import viser

from cdm_console.console.change_marks import NO_CHANGES, Change
from cdm_console.console.history import SignalHistory
from cdm_console.console.param_widgets import ParamWidgets, Refused
from cdm_console.console.plots import ChartData, PlotPanel
from cdm_console.params import ParamSet
from cdm_console.sim.simulation import PlotSpec


class ChartsPanel:
    """Window setting on top, one chart per `PlotSpec` of the current run below it."""

    def __init__(self, gui: viser.GuiApi, container: viser.GuiTabHandle, settings: ParamSet, on_refused: Refused,
                 *, apply_interval_s: float) -> None:
        self._gui = gui
        self._container = container
        self._settings = settings
        plot_params = [p for p in settings.declarations.values() if p.group == "plots"]
        with container:
            self.settings = ParamWidgets(gui, plot_params, settings.values,
                                         lambda name, value, _client: settings.set(name, value), on_refused,
                                         apply_interval_s=apply_interval_s, group_folders=False)
            self.newest_change = gui.add_markdown(f"*{NO_CHANGES}*")
            """The newest parameter change marked on the charts (dashed vertical lines), in words."""
        self.plots: PlotPanel | None = None
        self.updates = 0
        """Frames of chart data sent, over every chart this panel has shown."""

    def rebuild(self, specs: tuple[PlotSpec, ...], history: SignalHistory, changes: Sequence[Change] = ()) -> None:
        """Replace the charts with new ones for the run now loaded, starting from `history`.

        Called for every new run and every restart of sim time (reset, loop), not only when the
        specs change: the browser's chart keeps its x range *relative* to the data it last drew
        (viser's uPlot component, to keep a user's zoom), so a time axis that jumps back to 0
        inside one chart can leave that chart showing a stale or blown-up window for good. A new
        chart starts from the data it is created with. Call with the runtime's lock held.
        """
        if self.plots is not None:
            self.plots.remove()
        self.plots = PlotPanel(self._gui, self._container, specs, history, float(self._settings["plot_window_s"]),
                               changes)

    def collect(self, history: SignalHistory, changes: Sequence[Change] = ()) -> list[ChartData]:
        """The data every chart will show, with the change marks (call with the runtime's lock held: it copies)."""
        assert self.plots is not None
        return self.plots.collect(history, float(self._settings["plot_window_s"]), changes)

    def send(self, data: list[ChartData]) -> None:
        """Push collected data to the browsers (no lock needed)."""
        assert self.plots is not None
        self.plots.send(data)
        text = f"*Marked: {self.plots.newest}*" if self.plots.newest != NO_CHANGES else f"*{NO_CHANGES}*"
        if self.newest_change.content != text:
            self.newest_change.content = text
        self.updates += 1
