"""A text entry for an exact parameter value, parsed by the server so garbage is refused as typed.

viser's number box beside a slider parses in the browser and sends only what it made of the
text ("1e308" arrives as 1308, "5,5" as 55, "abc" not at all), so the server cannot tell the
operator what was wrong. Here the text itself is sent: "Set" (or Enter) parses it with the
parameter's own rules and either applies the value or refuses it, quoting what was typed.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import viser

from cdm_console.console.folders import filled_folder
from cdm_console.console.guard import guarded
from cdm_console.console.param_widgets import ParamWidgets, Refused, param_label
from cdm_console.params import Param, ParamError


def refusal(label: str, text: str, error: ParamError, kept: Any) -> str:
    """The refusal line: what was typed (quoted as is), for which parameter, why, and what stays."""
    return f'Refused "{text}" typed for {label}: {error}. Kept {kept!r}.'


def typed_number(box: viser.GuiTextHandle, param: Param, kept: Any) -> Any:
    """The number typed in a text `box`, parsed by the server with `param`'s rules (the box's own check).

    Garbage raises `ParamError` with the refusal line quoting the text, and the box shows `kept`
    (the value that stays in use) again.
    """
    text = box.value
    try:
        return param.parse(text)
    except ParamError as error:
        box.value = str(kept)  # to its last digit: Next or Enter applies the box's text again
        raise ParamError(refusal(box.label, text, error, kept)) from None


class TypedValue:
    """A 'Type a value' folder: which parameter, the text, and a Set button (Enter submits too)."""

    def __init__(self, gui: viser.GuiApi, widgets: Callable[[], ParamWidgets | None], on_refused: Refused,
                 report: Callable[[str], None]) -> None:
        self._widgets = widgets
        self._on_refused = on_refused
        self._report = report
        self._names: dict[str, str] = {}
        """Parameter name of each label offered."""
        with filled_folder(gui, "Type a value"):
            form = gui.add_form(None)
            with form:
                self.choice = gui.add_dropdown("Type for", ("—",), hint="Which parameter the typed value is for")
                self.text = gui.add_text("Typed value", "", hint="A number in the parameter's unit, e.g. 12.5 "
                                                                 "or 1.5e-3; Enter or Set applies it")
                self.button = gui.add_button("Set", icon=viser.Icon.CHECK)
        submit = guarded(lambda event: self.submit(self.choice.value, self.text.value, event.client), on_refused,
                         what="Typed value")
        form.on_submit(submit)
        self.button.on_click(submit)

    def rebuild(self) -> None:
        """Offer the numeric parameters of the run now loaded (the value in use is on each slider)."""
        widgets = self._widgets()
        assert widgets is not None
        self._names = {param_label(p): p.name for p in widgets.params.values() if p.kind in ("int", "float")}
        labels = tuple(self._names) or ("—",)
        self.choice.options = labels
        if self.choice.value not in labels:
            self.choice.value = labels[0]

    def submit(self, label: str, text: str, client: viser.ClientHandle | None = None) -> Any:
        """Parse `text` for the parameter labelled `label` and apply it; refuse it quoting `text`.

        Returns the stored value, or None when it was refused.
        """
        widgets = self._widgets()
        name = self._names.get(label)
        if widgets is None or name is None:
            self._on_refused(f'Refused "{text}": choose a parameter first', client)
            return None
        try:
            stored = widgets.type_in(name, widgets.params[name].parse(text), client)
        except ParamError as error:
            self._on_refused(refusal(label, text, error, widgets.values[name]), client)
            return None
        self._report(f"{label} = {stored:g} (typed)")
        return stored
