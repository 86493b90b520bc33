"""Restoring defaults (one parameter, one group, all) and a stop notice that names the change before it."""

from __future__ import annotations

from cdm_console.console.app import ConsoleApp, stopped_notice
from cdm_console.console.panels.tune import EVERYTHING
from cdm_console.console.param_widgets import param_label

from .conftest import wait_until


def change(app: ConsoleApp, name: str, value: float) -> None:
    assert app.tune.widgets is not None and app.runtime.sim is not None
    app.tune.widgets.handles[name].value = value
    wait_until(lambda: app.runtime.sim is not None and app.runtime.sim.params.checked(name, value) == value
               and (name, value) in app.runtime.sim._queued)
    app.runtime.step_once()


def test_restore_one_parameter_then_all(app: ConsoleApp) -> None:
    sim = app.runtime.sim
    assert sim is not None and app.tune.widgets is not None
    change(app, "kp", 80.0)
    change(app, "tau_m", 3.0)
    assert app.runtime.changed_params() == {"kp": 80.0, "tau_m": 3.0}
    label = param_label(sim.params.declaration("kp"))
    assert label in app.tune.restore_choice.options
    app.tune.restore_choice.value = label
    app.tune.restore_button.value = "Restore defaults"  # as the page's click sends it
    wait_until(lambda: "Restored kp = 40.0" in app.header.notice)
    app.runtime.step_once()
    assert app.runtime.changed_params() == {"tau_m": 3.0} and app.tune.widgets.handles["kp"].value == 40.0
    assert app.tune.restore(EVERYTHING) == {"tau_m": 5.0}
    app.runtime.step_once()
    assert app.runtime.changed_params() == {} and app.tune.widgets.handles["tau_m"].value == 5.0
    assert app.tune.restore(EVERYTHING) == {}
    assert "Nothing to restore" in app.header.notice


def test_a_group_restores_only_its_members(app: ConsoleApp) -> None:
    sim = app.runtime.sim
    assert sim is not None
    change(app, "kp", 80.0)
    change(app, "load_mass", 1.0)
    group = next(o for o in app.tune.restore_choice.options if o.lower() == "group: plant")
    app.tune.restore(group)
    app.runtime.step_once()
    assert app.runtime.changed_params() == {"kp": 80.0}


def test_the_stop_notice_names_the_change_before_it_and_the_way_out() -> None:
    text = stopped_notice("signal x diverged", (3.2, "K2", 0.0), {"K2": 0.0})
    assert "It followed K₂ — cable-loop velocity gain = 0.0 at t = 3.20 s" in text
    assert "Restore defaults in Tune" in text
    assert stopped_notice("diverged", None, {}).endswith("Press Reset.")
