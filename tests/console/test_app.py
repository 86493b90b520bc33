"""The console driven from Python through its GUI handles: each change must reach the plant."""

from __future__ import annotations

import asyncio
import urllib.request
from types import SimpleNamespace

import numpy as np
import pytest

from cdm_console.console.access import is_loopback
from cdm_console.console.app import ConsoleApp

from .conftest import wait_until
from .ws_client import watching


def tune_handle(app: ConsoleApp, name: str):
    assert app.tune.widgets is not None
    return app.tune.widgets.handles[name]


def test_page_is_served(app: ConsoleApp) -> None:
    with urllib.request.urlopen(app.url, timeout=5) as response:
        assert response.status == 200


def test_tune_panel_is_generated_from_the_declarations(app: ConsoleApp) -> None:
    sim = app.runtime.sim
    assert sim is not None and app.tune.widgets is not None
    assert set(app.tune.widgets.handles) == set(sim.params.declarations)
    slider = tune_handle(app, "tau_m")
    assert (slider.min, slider.max, slider.step, slider.value) == (0.5, 20.0, 0.1, 5.0)
    assert slider.label == "τ_m — joint-torque bound [N·m]" and "[0.5, 20] N·m" in slider.hint
    assert "Code name tau_m" in slider.hint
    assert tune_handle(app, "shape").options == ("sine", "hold")


def test_tau_m_slider_sets_the_bound_used_on_the_next_tick(app: ConsoleApp) -> None:
    sim = app.runtime.sim
    assert sim is not None
    tune_handle(app, "shape").value = "hold"
    app.runtime.request_drag(np.array([0.0, 0.0, -0.4]))
    for _ in range(300):
        app.runtime.step_once()
    assert abs(sim.tau) == pytest.approx(5.0)
    tune_handle(app, "tau_m").value = 3.0
    wait_until(lambda: sim._queued)
    app.runtime.step_once()
    assert sim.params["tau_m"] == 3.0
    assert abs(sim.tau) == pytest.approx(3.0)


def test_a_drag_applies_at_a_bounded_rate_and_its_final_value_on_release(app: ConsoleApp) -> None:
    sim = app.runtime.sim
    assert sim is not None
    clock = SimpleNamespace(now=1000.0)
    assert app.tune.widgets is not None
    app.tune.widgets.clock = lambda: clock.now  # the widgets' clock stands still
    slider = tune_handle(app, "kp")
    slider.value = 41.0  # the drag starts: applies at once
    assert sim._queued == [("kp", 41.0)]
    for value in (45.0, 52.0, 60.0):  # the drag goes on within the interval: nothing more applies yet
        slider.value = value
    app.tune.flush()
    assert sim._queued == [("kp", 41.0)]
    clock.now += 0.06  # the app's interval has passed: the newest value (the release) applies, the others never
    wait_until(lambda: sim._queued[-1] == ("kp", 60.0))
    assert sim._queued == [("kp", 41.0), ("kp", 60.0)]


def test_out_of_range_typed_value_is_refused_with_the_range(app: ConsoleApp) -> None:
    slider = tune_handle(app, "tau_m")
    slider.value = 99.0
    wait_until(lambda: "Refused" in app.header.notice)
    assert "tau_m = 99 is out of range [0.5, 20] N·m" in app.header.notice
    wait_until(lambda: slider.value == 5.0)
    assert app.runtime.sim is not None and app.runtime.sim.params["tau_m"] == 5.0


def test_a_bound_chosen_on_purpose_is_accepted(app: ConsoleApp) -> None:
    tune_handle(app, "tau_m").value = 20.0
    wait_until(lambda: app.runtime.sim is not None and app.runtime.sim._queued == [("tau_m", 20.0)])


def test_run_buttons_pause_resume_step_reset(app: ConsoleApp) -> None:
    buttons = app.run_panel.buttons
    buttons.value = "Start"
    wait_until(lambda: app.runtime.status().t > 0.05)
    buttons.value = "Pause"
    t = app.runtime.status().t
    buttons.value = "Step"
    assert app.runtime.status().t == pytest.approx(t + 0.001)
    buttons.value = "Reset"
    assert app.runtime.status().t == 0.0


def test_speed_setting_reaches_the_runtime(app: ConsoleApp) -> None:
    app.run_panel.settings.handles["speed"].value = "max"
    assert app.runtime.speed is None
    app.run_panel.settings.handles["speed"].value = "0.5"
    assert app.runtime.speed == 0.5


def test_switching_controller_rebuilds_the_tune_panel(app: ConsoleApp) -> None:
    app.run_panel.controller.value = "pd"
    wait_until(lambda: app.tune.widgets is not None and "tau_m" not in app.tune.widgets.handles)
    assert app.runtime.spec is not None and app.runtime.spec.controller == "pd"
    app.run_panel.experiment.value = "comply"
    wait_until(lambda: app.runtime.sim is not None and app.runtime.sim.experiment_name == "comply")


def test_switching_robot_rebuilds_the_scene(app: ConsoleApp) -> None:
    first = app.scene
    app.run_panel.robot.value = "pendulum2"
    wait_until(lambda: app.scene is not first and app.scene is not None)
    assert app.runtime.spec is not None and app.runtime.spec.robot == "pendulum2"
    assert app.run_panel.robot.value == "pendulum2"


@pytest.mark.usefixtures("tab")
def test_plots_follow_the_specs_and_fill_while_running(app: ConsoleApp) -> None:
    plots = app.charts.plots
    assert plots is not None and len(plots.handles) == 3
    assert plots.handles[1].series[2]["dash"] == (6.0, 4.0)  # the bound is dashed
    app.runtime.resume()
    wait_until(lambda: plots.handles[0].data[0].size > 20)
    t = plots.handles[0].data[0]
    assert np.all(np.diff(t) > 0)


def test_nothing_is_drawn_without_a_tab_and_a_late_tab_gets_the_whole_window(app: ConsoleApp) -> None:
    plots, scene = app.charts.plots, app.scene
    assert plots is not None and scene is not None
    for _ in range(1500):  # 1.5 s of sim time, stepped by hand with no tab open
        app.runtime.step_once()
    frames = app.frames
    wait_until(lambda: app.frames > frames + 3)  # the render loop went round meanwhile
    assert scene.frames_drawn == 0 and app.charts.updates == 0
    assert plots.handles[0].data[0][-1] < 0.1  # the charts still hold what they were built with
    with watching(app):
        wait_until(lambda: app.charts.updates > 0 and scene.frames_drawn > 0)
        t = plots.handles[0].data[0]
        assert t[0] <= 0.01 and t[-1] == app.runtime.history.latest_t()  # the whole run so far, to its last sample


@pytest.mark.usefixtures("tab")
def test_plot_window_setting_limits_the_span(app: ConsoleApp) -> None:
    app.charts.settings.handles["plot_window_s"].value = 2.0
    wait_until(lambda: app.settings["plot_window_s"] == 2.0)
    for _ in range(2500):  # 2.5 s of sim time, paused: stepped by hand
        app.runtime.step_once()
    plots = app.charts.plots
    assert plots is not None
    wait_until(lambda: plots.handles[0].data[0][-1] >= 2.49)
    t = plots.handles[0].data[0]
    assert 1.9 <= t[-1] - t[0] <= 2.0 + 1e-9


@pytest.mark.usefixtures("tab")
def test_drag_handle_events_pull_the_tip(app: ConsoleApp) -> None:
    assert app.scene is not None
    drag = app.scene.drag
    event = SimpleNamespace(phase="update", end_position=(0.0, 0.0, -0.3))
    asyncio.run(drag._dragged(event))
    assert drag.grabbed
    for _ in range(300):
        app.runtime.step_once()
    sim = app.runtime.sim
    assert sim is not None and sim.theta > 0.05
    wait_until(lambda: app.scene is not None and app.scene.drag._label.visible)
    assert app.scene.drag._label.text.startswith("pull ")
    wait_until(lambda: "Pulling the tip with" in app.status.text.content)
    asyncio.run(drag._dragged(SimpleNamespace(phase="end", end_position=(0.0, 0.0, -0.3))))
    app.runtime.step_once()
    assert sim._drag is None and not drag.grabbed


def test_status_shows_alarms_and_a_divergence_without_dying(app: ConsoleApp) -> None:
    tune_handle(app, "shape").value = "hold"
    app.runtime.request_drag(np.array([0.0, 0.0, -0.4]))
    for _ in range(300):
        app.runtime.step_once()
    wait_until(lambda: "torque at its bound" in app.status.text.content)
    tune_handle(app, "damping_scale").value = -5.0
    app.runtime.request_drag(None)
    wait_until(lambda: app.runtime.sim is not None and app.runtime.sim._queued)
    app.runtime.resume()
    wait_until(lambda: "Stopped" in app.status.text.content)
    assert "diverged" in app.status.text.content or "not finite" in app.status.text.content
    wait_until(lambda: "Stopped" in app.header.notice)
    with urllib.request.urlopen(app.url, timeout=5) as response:
        assert response.status == 200


def test_preset_runs_the_experiment_and_shows_the_paper_value(app: ConsoleApp) -> None:
    app.runtime.set_speed(None)
    labels = [b.label for b in app.presets._buttons]
    assert labels == ["track · load_mass = 0", "track · load_mass = 1", "comply · paper setting"]
    app.presets._buttons[1].value = True  # click
    wait_until(lambda: app.runtime.result is not None)  # (the console loops: the run starts over after it)
    wait_until(lambda: "| mae_deg |" in app.presets.results.content)
    assert "| 1.5 |" in app.presets.results.content


@pytest.mark.usefixtures("tab")
def test_scene_and_gauge_follow_the_frame(app: ConsoleApp) -> None:
    app.runtime.resume()
    wait_until(lambda: app.scene is not None and app.scene.frames_drawn > 5)
    assert "τ" in app.header._gauges.content and "within bounds" in app.header._gauges.content
    assert "Cable tension" in app.header._legend.content


def test_loopback_detection() -> None:
    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.5")
