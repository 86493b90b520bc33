"""A value typed as text is parsed by the server: applied when it is a number in range, else refused quoting it."""

from __future__ import annotations

import pytest

from cdm_console.console.app import ConsoleApp
from cdm_console.console.param_widgets import param_label

from .conftest import wait_until


@pytest.mark.parametrize("typed", ["1e308", "5,5", "abc", "NaN", "", "-inf", "2 0"])
def test_garbage_is_refused_quoting_what_was_typed(app: ConsoleApp, typed: str) -> None:
    sim = app.runtime.sim
    assert sim is not None and app.tune.widgets is not None
    label = param_label(sim.params.declaration("tau_m"))
    before = sim.params.as_dict()["tau_m"]
    assert app.tune.typed.submit(label, typed) is None
    assert f'Refused "{typed}" typed for {label}' in app.header.notice
    assert f"Kept {before!r}" in app.header.notice
    app.runtime.step_once()
    assert sim.params.as_dict()["tau_m"] == before and app.tune.widgets.handles["tau_m"].value == before


def test_a_typed_number_applies_and_moves_the_slider(app: ConsoleApp) -> None:
    sim = app.runtime.sim
    assert sim is not None and app.tune.widgets is not None
    label = param_label(sim.params.declaration("tau_m"))
    assert label in app.tune.typed.choice.options
    app.tune.typed.choice.value = label
    app.tune.typed.text.value = " 3.5 "
    app.tune.typed.button.value = "Set"  # as the page's click sends it
    wait_until(lambda: app.tune.widgets is not None and app.tune.widgets.values["tau_m"] == 3.5)
    app.runtime.step_once()
    assert sim.params.as_dict()["tau_m"] == 3.5 and app.tune.widgets.handles["tau_m"].value == 3.5
    assert app.runtime.changed_params() == {"tau_m": 3.5}
