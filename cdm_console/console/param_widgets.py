"""Widgets generated from `Param` declarations, one per parameter, applied live at a bounded rate.

Nothing here knows which parameters exist: sliders, dropdowns and checkboxes are derived from
each declaration's kind, range, step, unit and description. A value from a slider or a text field
applies at once, unless the same widget applied one less than
`apply_interval_s` ago: then it waits until that interval has passed, and only the newest waiting
value applies. So a drag in progress reaches the plant every `apply_interval_s` and its final value
right after the release, and the server never writes to a widget while the operator is moving it.
A refused value (out of range) is reported through `on_refused` and the widget snaps back.
"""

from __future__ import annotations

import math
import re
import threading
import time
from collections.abc import Callable, Iterable, Mapping
from typing import Any

import viser

from cdm_console.console.folders import filled_folder
from cdm_console.console.guard import guarded
from cdm_console.console.labels import label_of
from cdm_console.params import Param, ParamError

Apply = Callable[[str, Any, "viser.ClientHandle | None"], Any]
"""Validate and store a value asked for by a client (None: the server); returns it as stored or raises ParamError."""
Refused = Callable[[str, "viser.ClientHandle | None"], None]
"""Show a refusal message (to the client that typed it, when known)."""


LOG_DECADES = 4
"""A number range spanning at least this many decades (from a positive low) gets a logarithmic slider."""


def is_logarithmic(param: Param) -> bool:
    """Whether the parameter's slider moves in decades (the range spans `LOG_DECADES` or more)."""
    return (param.kind == "float" and param.low is not None and param.high is not None and param.low > 0
            and math.log10(param.high / param.low) >= LOG_DECADES)


def param_label(param: Param) -> str:
    """Widget label: the human name (symbol and words) with its unit; a log slider says so."""
    name = label_of(param.name) or _from_description(param)
    unit = param.unit if param.unit not in ("", "-") else ""
    if is_logarithmic(param):
        return f"{name} [log₁₀ {unit}]".replace(" ]", "]")
    return f"{name} [{unit}]" if unit else name


def param_hint(param: Param) -> str:
    """Hover text: the description, the allowed range, when a change takes effect, the code name."""
    when = "applies at the next control tick" if param.live else "applies at the next reset"
    decades = " The slider moves in decades: 3 means 10³." if is_logarithmic(param) else ""
    return (f"{param.description} — allowed {param.range_text()}; {when}.{decades} "
            f"Code name {param.name} (CLI: --set {param.name}=…).")


def _from_description(param: Param) -> str:
    """A label for a parameter the console's table does not name (a plug-in's): its description's first clause."""
    words = re.split(r"[;(—]| - ", param.description, maxsplit=1)[0].strip().rstrip(".,:")
    return words[:1].upper() + words[1:] if words and words != param.name else f"{param.name} (no description)"


def to_widget(param: Param, value: Any) -> Any:
    """The widget's value for a parameter value (its exponent on a log slider)."""
    return round(math.log10(value), 3) if is_logarithmic(param) and value > 0 else value


def from_widget(param: Param, shown: Any) -> Any:
    """The parameter value a widget's value stands for (four significant digits from a log slider)."""
    return float(f"{10.0 ** shown:.4g}") if is_logarithmic(param) else shown


def _slider_step(param: Param) -> float:
    assert param.low is not None and param.high is not None
    if param.step is not None:
        return param.step
    return 1 if param.kind == "int" else (param.high - param.low) / 200.0


class ParamWidgets:
    """The widgets of a collection of parameters, placed in the GUI container active at creation."""

    def __init__(
        self,
        gui: viser.GuiApi,
        params: Iterable[Param],
        values: Mapping[str, Any],
        apply: Apply,
        on_refused: Refused,
        *,
        apply_interval_s: float = 0.05,
        group_folders: bool = True,
    ) -> None:
        self._apply = apply
        self._on_refused = on_refused
        self._interval_s = apply_interval_s
        self.clock: Callable[[], float] = time.monotonic
        """Seconds, for the apply interval (a test may stand it still)."""
        self._lock = threading.RLock()
        """Re-entrant: assigning a widget's value runs its callback in the same thread."""
        self._pending: dict[str, tuple[Any, viser.ClientHandle | None]] = {}
        """The newest value of each widget still waiting for its interval, and the tab that sent it."""
        self._applied_at: dict[str, float] = {}
        """When a value of each widget was last applied (monotonic seconds)."""
        self.params: dict[str, Param] = {p.name: p for p in params}
        self.values: dict[str, Any] = {name: values[name] for name in self.params}
        self.handles: dict[str, Any] = {}
        self._folders: list[Any] = []
        groups: dict[str, list[Param]] = {}
        for p in self.params.values():
            groups.setdefault(p.group, []).append(p)
        for group, members in groups.items():
            if group_folders:
                with filled_folder(gui, group.replace("_", " ").capitalize()) as folder:
                    self._add_all(gui, members)
                self._folders.append(folder)
            else:
                self._add_all(gui, members)

    def _add_all(self, gui: viser.GuiApi, members: list[Param]) -> None:
        for p in members:
            self.handles[p.name] = self._add_one(gui, p)

    def _add_one(self, gui: viser.GuiApi, p: Param) -> Any:
        value = self.values[p.name]
        label, hint = param_label(p), param_hint(p)
        if p.kind == "bool":
            handle = gui.add_checkbox(label, bool(value), hint=hint)
        elif p.kind == "choice":
            handle = gui.add_dropdown(label, p.choices, initial_value=str(value), hint=hint)
        elif p.kind == "text":
            handle = gui.add_text(label, str(value), hint=hint)
        elif is_logarithmic(p):
            assert p.low is not None and p.high is not None
            handle = gui.add_slider(label, to_widget(p, p.low), to_widget(p, p.high), 0.01, to_widget(p, value),
                                    hint=hint)
        else:
            assert p.low is not None and p.high is not None
            cast = int if p.kind == "int" else float
            handle = gui.add_slider(
                label, cast(p.low), cast(p.high), cast(_slider_step(p)), cast(value), hint=hint
            )
        throttled = p.kind in ("int", "float", "text")

        def on_update(event: viser.GuiEvent) -> None:
            shown = event.target.value
            # A log slider's echo of the stored value is that value, not a rounded neighbour of it.
            same = shown == to_widget(p, self.values[p.name])
            value = self.values[p.name] if same else from_widget(p, shown)
            self._received(p.name, value, event.client, throttled)

        handle.on_update(guarded(on_update, self._on_refused, what=f"Changing {p.name}"))
        return handle

    def _received(self, name: str, value: Any, client: viser.ClientHandle | None, throttled: bool) -> None:
        with self._lock:
            if name not in self.handles:
                return  # a message for widgets removed by a rebuild
            if value == self.values[name]:
                # The widget is back at the stored value (a snap-back, or dragged there and back).
                self._pending.pop(name, None)
                return
            self._pending[name] = (value, client)
            due = not throttled or self.clock() - self._applied_at.get(name, -math.inf) >= self._interval_s
        if due:
            self._apply_pending(name)

    def flush(self, *, force: bool = False) -> None:
        """Apply every waiting value whose widget's interval has passed (all of them if `force`)."""
        now = self.clock()
        with self._lock:
            due = [n for n in self._pending if force or now - self._applied_at.get(n, -math.inf) >= self._interval_s]
        for name in due:
            self._apply_pending(name)

    def _apply_pending(self, name: str) -> None:
        with self._lock:
            item = self._pending.pop(name, None)
            if item is None:
                return
            self._applied_at[name] = self.clock()
            self._commit(name, *item)  # under the lock: two values of one widget never apply out of order

    def _commit(self, name: str, value: Any, client: viser.ClientHandle | None) -> None:
        if value == self.values[name]:
            self.show(name, value)  # stored meanwhile by another way in (a preset, typed text): put the widget right
            return
        try:
            stored = self._apply(name, value, client)
        except ParamError as error:
            self._on_refused(f"Refused: {error}. Kept {self.values[name]!r}.", client)
            self.show(name, self.values[name])
            return
        self.values[name] = stored
        if stored != value:
            self.show(name, stored)

    def type_in(self, name: str, value: Any, client: viser.ClientHandle | None) -> Any:
        """Apply a value typed as text (parsed already) at once and show it; raises `ParamError` if refused."""
        with self._lock:
            self._pending.pop(name, None)
            self._applied_at[name] = self.clock()
            stored = self._apply(name, value, client)
            self.show(name, stored)
            return stored

    def show(self, name: str, value: Any) -> None:
        """Display a value decided elsewhere (a snap-back, another panel); does not re-apply it."""
        with self._lock:
            self.values[name] = value
            self._pending.pop(name, None)
            handle = self.handles.get(name)
            if handle is not None:  # None: the widgets were removed (a rebuild) while a refusal was on its way
                handle.value = to_widget(self.params[name], value)

    def remove(self) -> None:
        """Remove every widget (the run was replaced)."""
        with self._lock:
            for handle in self.handles.values():
                handle.remove()
            for folder in self._folders:
                folder.remove()
            self.handles.clear()
            self._folders.clear()
            self._pending.clear()
