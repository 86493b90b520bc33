"""The Tune tab: one widget per declared parameter of the running controller, trajectory and plant.

Generated entirely from the run's `ParamSet` declarations and rebuilt whenever a new run is
built; a change goes to the runtime and applies at the next control tick without stopping.
Above the widgets, "Type a value" takes an exact value as text (garbage is refused, quoted) and
"Restore defaults" puts one parameter, one group or all of them back to the run's own values
(the paper's variant where it sets one).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import viser

from cdm_console.console.guard import guarded
from cdm_console.console.param_widgets import ParamWidgets, Refused, param_label
from cdm_console.console.runtime import Runtime
from cdm_console.console.sharing import Sharing
from cdm_console.console.typed_value import TypedValue
from cdm_console.params import ParamError

EVERYTHING = "all parameters"
GROUP = "group: "


class TunePanel:
    """The generated parameter widgets of the current run, inside one folder that is rebuilt per run."""

    def __init__(self, gui: viser.GuiApi, container: viser.GuiTabHandle, runtime: Runtime, on_refused: Refused,
                 report: Callable[[str], None], *, apply_interval_s: float, sharing: Sharing | None = None) -> None:
        self._gui = gui
        self._container = container
        self._runtime = runtime
        self._on_refused = on_refused
        self._report = report
        self._apply_interval_s = apply_interval_s
        self._sharing = sharing
        with container:
            self._intro = gui.add_markdown("")
            self.typed = TypedValue(gui, lambda: self.widgets, on_refused, report)
            self.restore_choice = gui.add_dropdown("Restore", (EVERYTHING,),
                                                   hint="What to put back to the run's own values")
            self.restore_button = gui.add_button("Restore defaults", hint="Back to the experiment's values "
                                                 "(the paper's variant where it sets one)")
        self.restore_button.on_click(guarded(lambda event: self.restore(self.restore_choice.value, event.client),
                                             on_refused, what="Restore defaults"))
        self._names: dict[str, list[str]] = {}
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
                               "hover a control for its range and code name.")
        groups: dict[str, list[str]] = {}
        for p in declarations:
            groups.setdefault(p.group, []).append(p.name)
        self._names = {EVERYTHING: [p.name for p in declarations],
                       **{GROUP + group.replace("_", " ").capitalize(): names for group, names in groups.items()},
                       **{param_label(p): [p.name] for p in declarations}}
        self.restore_choice.options = tuple(self._names)
        self.restore_choice.value = EVERYTHING
        with self._container:
            self.widgets = ParamWidgets(self._gui, declarations, values, self._apply, self._on_refused,
                                        apply_interval_s=self._apply_interval_s)
        self.typed.rebuild()

    def restore(self, choice: str, client: viser.ClientHandle | None = None) -> dict[str, object]:
        """Put the chosen parameter(s) back to the run's own values; show them and say what changed."""
        if choice not in self._names:
            raise ParamError(f"nothing to restore called {choice!r}")
        actor = None if self._sharing is None else self._sharing.actor_of(client)
        restored = self._runtime.restore(self._names[choice], by=None if actor is None else actor.as_dict())
        if actor is not None and self._sharing is not None and restored:
            self._sharing.audit.record(actor, f"restored {', '.join(restored)}")
        if self.widgets is not None:
            for name, value in restored.items():
                self.widgets.show(name, value)
        if not restored:
            self._report(f"Nothing to restore: {choice} already at the run's own values.")
        else:
            shown = ", ".join(f"{name} = {value}" for name, value in restored.items())
            self._report(f"Restored {shown}.")
        return restored

    def _apply(self, name: str, value: Any, client: viser.ClientHandle | None) -> Any:
        """Queue the change for the run, naming who asked for it (in the audit and the session's record)."""
        actor = None if self._sharing is None else self._sharing.actor_of(client)
        stored = self._runtime.set_param(name, value, by=None if actor is None else actor.as_dict())
        if actor is not None and self._sharing is not None:
            self._sharing.audit.record(actor, f"set {name} = {stored}")
        return stored

    def flush(self) -> None:
        """Commit slider values whose interval has passed."""
        if self.widgets is not None:
            self.widgets.flush()
