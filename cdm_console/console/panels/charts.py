"""The Live plots window: the run's uPlot charts and the rolling-window setting."""

from __future__ import annotations

import numpy as np
import viser

from cdm_console.console.history import SignalHistory
from cdm_console.console.param_widgets import ParamWidgets, Refused
from cdm_console.console.plots import PlotPanel
from cdm_console.params import ParamSet
from cdm_console.sim.simulation import PlotSpec


class ChartsPanel:
    """Window setting on top, one chart per `PlotSpec` of the current run below it."""

    def __init__(self, gui: viser.GuiApi, container: viser.GuiTabHandle, settings: ParamSet, on_refused: Refused,
                 *, quiet_s: float) -> None:
        self._gui = gui
        self._container = container
        self._settings = settings
        plot_params = [p for p in settings.declarations.values() if p.group == "plots"]
        with container:
            self.settings = ParamWidgets(gui, plot_params, settings.values,
                                         lambda name, value, _client: settings.set(name, value), on_refused,
                                         quiet_s=quiet_s, group_folders=False)
        self.plots: PlotPanel | None = None

    def rebuild(self, specs: tuple[PlotSpec, ...]) -> None:
        """Replace the charts with those of the run now loaded."""
        if self.plots is not None:
            self.plots.remove()
        with self._container:
            self.plots = PlotPanel(self._gui, specs)

    def collect(self, history: SignalHistory) -> list[tuple[np.ndarray, ...]]:
        """The data every chart will show (call with the runtime's lock held: it copies)."""
        assert self.plots is not None
        return self.plots.collect(history, float(self._settings["plot_window_s"]))

    def send(self, data: list[tuple[np.ndarray, ...]]) -> None:
        """Push collected data to the browsers (no lock needed)."""
        assert self.plots is not None
        self.plots.send(data)
