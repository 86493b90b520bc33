"""The Tune tab: one widget per declared parameter of the running controller, trajectory and plant.

Generated entirely from the run's `ParamSet` declarations and rebuilt whenever a new run is
built; a change goes to the runtime and applies at the next control tick without stopping.
"""

from __future__ import annotations

from typing import Any

import viser

from cdm_console.console.param_widgets import ParamWidgets, Refused
from cdm_console.console.runtime import Runtime
from cdm_console.console.sharing import Sharing


class TunePanel:
    """The generated parameter widgets of the current run, inside one folder that is rebuilt per run."""

    def __init__(self, gui: viser.GuiApi, container: viser.GuiTabHandle, runtime: Runtime, on_refused: Refused,
                 *, quiet_s: float, sharing: Sharing | None = None) -> None:
        self._gui = gui
        self._container = container
        self._runtime = runtime
        self._on_refused = on_refused
        self._quiet_s = quiet_s
        self._sharing = sharing
        with container:
            self._intro = gui.add_markdown("")
        self.widgets: ParamWidgets | None = None

    def rebuild(self) -> None:
        """Replace the widgets with those of the run now loaded."""
        if self.widgets is not None:
            self.widgets.remove()
        with self._runtime.lock:
            sim = self._runtime.sim
            assert sim is not None
            declarations = list(sim.params.declarations.values())
            values = sim.params.as_dict()
            title = f"{sim.controller_name} · {sim.experiment_name}"
        self._intro.content = (f"**{title}** — changes apply at the next control tick; "
                               "hover a name for its range.")
        with self._container:
            self.widgets = ParamWidgets(self._gui, declarations, values, self._apply, self._on_refused,
                                        quiet_s=self._quiet_s)

    def _apply(self, name: str, value: Any, client: viser.ClientHandle | None) -> Any:
        """Queue the change for the run, naming who asked for it (in the audit and the session's record)."""
        actor = None if self._sharing is None else self._sharing.actor_of(client)
        stored = self._runtime.set_param(name, value, by=None if actor is None else actor.as_dict())
        if actor is not None and self._sharing is not None:
            self._sharing.audit.record(actor, f"set {name} = {stored}")
        return stored

    def flush(self) -> None:
        """Commit slider values that have come to rest."""
        if self.widgets is not None:
            self.widgets.flush()
