"""Widgets generated from `Param` declarations, one per parameter, with commit-on-release semantics.

Nothing here knows which parameters exist: sliders, dropdowns and checkboxes are derived from
each declaration's kind, range, step, unit and description. A slider (or its typed box) or a text
field commits only once its value has been still for `quiet_s` — a drag in progress, or a number half typed,
never reaches the plant — and the server never writes to a widget while the operator is moving it.
A refused value (out of range) is reported through `on_refused` and the widget snaps back.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterable, Mapping
from typing import Any

import viser

from cdm_console.params import Param, ParamError

CLAMP_ECHO_S = 2.0
"""How long after a refusal a bound arriving from the same widget is taken as the box's clamp."""

Apply = Callable[[str, Any, "viser.ClientHandle | None"], Any]
"""Validate and store a value asked for by a client (None: the server); returns it as stored or raises ParamError."""
Refused = Callable[[str, "viser.ClientHandle | None"], None]
"""Show a refusal message (to the client that typed it, when known)."""


def param_label(param: Param) -> str:
    """Widget label: the name with its unit."""
    return f"{param.name} [{param.unit}]" if param.unit not in ("", "-") else param.name


def param_hint(param: Param) -> str:
    """Hover text: the description, the allowed range and when a change takes effect."""
    when = "applies at the next control tick" if param.live else "applies at the next reset"
    return f"{param.description} — allowed {param.range_text()}; {when}."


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
        quiet_s: float = 0.2,
        group_folders: bool = True,
    ) -> None:
        self._apply = apply
        self._on_refused = on_refused
        self._quiet_s = quiet_s
        self._lock = threading.Lock()
        self._pending: dict[str, tuple[Any, float, viser.ClientHandle | None]] = {}
        self._refused: dict[str, float] = {}
        """When a value of each parameter was last refused (monotonic seconds)."""
        self.params: dict[str, Param] = {p.name: p for p in params}
        self.values: dict[str, Any] = {name: values[name] for name in self.params}
        self.handles: dict[str, Any] = {}
        self._folders: list[Any] = []
        groups: dict[str, list[Param]] = {}
        for p in self.params.values():
            groups.setdefault(p.group, []).append(p)
        for group, members in groups.items():
            if group_folders:
                folder = gui.add_folder(group.replace("_", " ").capitalize())
                self._folders.append(folder)
                with folder:
                    self._add_all(gui, members)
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
        else:
            assert p.low is not None and p.high is not None
            cast = int if p.kind == "int" else float
            handle = gui.add_slider(
                label, cast(p.low), cast(p.high), cast(_slider_step(p)), cast(value), hint=hint
            )
        debounced = p.kind in ("int", "float", "text")

        def on_update(event: viser.GuiEvent) -> None:
            self._received(p.name, event.target.value, event.client, debounced)

        handle.on_update(on_update)
        return handle

    def _received(self, name: str, value: Any, client: viser.ClientHandle | None, debounced: bool) -> None:
        with self._lock:
            if value == self.values[name]:
                # The widget is back at the stored value (a snap-back, or dragged there and back).
                self._pending.pop(name, None)
                return
            if self._is_blur_clamp(name, value):
                self._pending.setdefault(name, (self.values[name], time.monotonic(), None))
                return  # the typed out-of-range value is what the operator meant: it is (or was) refused
            self._pending[name] = (value, time.monotonic(), client)
        if not debounced:
            self.flush(force=True)

    def _is_blur_clamp(self, name: str, value: Any) -> bool:
        """Whether `value` is the slider box clamping an out-of-range typed value to a bound.

        The box beside a viser slider clamps to the slider's range when it loses focus, and a
        slow browser may do so after the typed value was already refused: a bound that follows
        an out-of-range value (pending, or refused in the last `CLAMP_ECHO_S`) is that clamp,
        not the operator's choice.
        """
        if value not in (self.params[name].low, self.params[name].high):
            return False
        pending = self._pending.get(name)
        if pending is not None and self._out_of_range(name, pending[0]):
            return True
        refused = self._refused.get(name)
        return refused is not None and time.monotonic() - refused < CLAMP_ECHO_S

    def _out_of_range(self, name: str, value: Any) -> bool:
        try:
            self.params[name].validate(value)
        except ParamError:
            return True
        return False

    def flush(self, *, force: bool = False) -> None:
        """Commit every change that has been still for the quiet period (all of them if `force`)."""
        now = time.monotonic()
        with self._lock:
            due = {n: v for n, v in self._pending.items() if force or now - v[1] >= self._quiet_s}
            for name in due:
                del self._pending[name]
        for name, (value, _, client) in due.items():
            self._commit(name, value, client)

    def _commit(self, name: str, value: Any, client: viser.ClientHandle | None) -> None:
        if value == self.values[name]:
            self.show(name, value)  # a clamp echo held back by `_is_blur_clamp`: put the widget right
            return
        try:
            stored = self._apply(name, value, client)
        except ParamError as error:
            self._refused[name] = time.monotonic()
            self._on_refused(f"Refused: {error}. Kept {self.values[name]!r}.", client)
            self.show(name, self.values[name])
            return
        self.values[name] = stored
        if stored != value:
            self.show(name, stored)

    def show(self, name: str, value: Any) -> None:
        """Display a value decided elsewhere (a snap-back, another panel); does not re-apply it."""
        with self._lock:
            self.values[name] = value
            self._pending.pop(name, None)
        self.handles[name].value = value

    def remove(self) -> None:
        """Remove every widget (the run was replaced)."""
        for handle in self.handles.values():
            handle.remove()
        for folder in self._folders:
            folder.remove()
        self.handles.clear()
        self._folders.clear()
