"""The console on the real LIMS elbow kit, driven from Python through its handles."""

from __future__ import annotations

import urllib.request
from collections.abc import Iterator

import pytest

from cdm_console.console.app import ConsoleApp
from cdm_console.registry import get_kit, robot_names

from .conftest import wait_until
from .ws_client import watching


@pytest.fixture
def lims() -> Iterator[ConsoleApp]:
    """The LIMS console as `serve` opens it (Exp 1, proposed), but paused."""
    app = ConsoleApp("lims_elbow", port=0, apply_interval_s=0.05, start_paused=True).start()
    with watching(app):  # a tab: the console draws for open tabs only
        yield app
    app.stop()


def test_opens_on_experiment_1_with_the_proposed_controller(lims: ConsoleApp) -> None:
    assert lims.runtime.spec is not None
    assert (lims.runtime.spec.experiment, lims.runtime.spec.controller) == ("exp1", "proposed")
    assert lims.run_panel.robot.options == tuple(robot_names())  # every shipped robot, from the registry


def test_tune_panel_has_every_declared_parameter(lims: ConsoleApp) -> None:
    declared = get_kit("lims_elbow").declared_params("exp1", "proposed")
    assert lims.tune.widgets is not None
    assert set(lims.tune.widgets.handles) == {p.name for p in declared}
    assert lims.tune.widgets.handles["trajectory"].options == ("cosine_ramp", "sine", "steps", "hold", "waypoints")
    assert lims.tune.widgets.handles["waypoints"].value == "0:0, 2:10, 4:-5, 6:0"


def test_tau_m_from_the_panel_is_the_bound_of_the_next_tick(lims: ConsoleApp) -> None:
    sim = lims.runtime.sim
    assert sim is not None and lims.tune.widgets is not None
    lims.runtime.step_once()
    assert sim.record()["command.tau_m"][-1] == 13.8
    lims.tune.widgets.handles["tau_m"].value = 4.0
    wait_until(lambda: sim.changes.waiting())
    lims.runtime.step_once()
    assert sim.record()["command.tau_m"][-1] == 4.0
    wait_until(lambda: "[-4.00, +4.00]" in lims.header._gauges.content)


def test_a_bad_waypoint_list_is_refused_with_the_reason(lims: ConsoleApp) -> None:
    assert lims.tune.widgets is not None
    lims.tune.widgets.handles["waypoints"].value = "0:0, 1:200"
    wait_until(lambda: "Refused" in lims.header.notice)
    assert "waypoints" in lims.header.notice
    wait_until(lambda: lims.tune.widgets is not None and
               lims.tune.widgets.handles["waypoints"].value == "0:0, 2:10, 4:-5, 6:0")


def test_every_paper_variant_has_a_preset(lims: ConsoleApp) -> None:
    kit = get_kit("lims_elbow")
    assert len(lims.presets._buttons) == sum(len(kit.variants(e)) for e in kit.experiments)
    assert lims.presets._handles[0].content == "**Exp 1: cosine ramp with loads 0 / 0.7 / 1.5 kg**"
    assert lims.presets._buttons[1].label == "exp1 · load_kg = 0.7"


def test_experiment_3_preset_runs_and_shows_the_papers_minimum_tension(lims: ConsoleApp) -> None:
    lims.runtime.set_speed(None)
    button = next(b for b in lims.presets._buttons if b.label.startswith("exp3"))
    button.value = True
    wait_until(lambda: lims.runtime.result is not None, timeout_s=60)  # (it loops: the run starts over after it)
    wait_until(lambda: "min_tension_n" in lims.presets.results.content)
    row = next(line for line in lims.presets.results.content.splitlines() if line.startswith("| min_tension_n"))
    assert row.endswith("| 11.08 |")


def test_experiment_5_preset_places_the_stick(lims: ConsoleApp) -> None:
    button = next(b for b in lims.presets._buttons if b.label.startswith("exp5"))
    button.value = True
    wait_until(lambda: lims.runtime.frame is not None and lims.runtime.frame.obstacles)
    assert lims.runtime.frame.obstacles[0].break_force_n == 3.0
    # the render thread adds the label, then writes its text: wait for both
    wait_until(lambda: lims.scene is not None and "stick" in lims.scene._obstacles._labels
               and lims.scene._obstacles._labels["stick"].text.endswith("/3 N"))


def test_a_diverging_run_is_paused_with_the_reason_and_the_server_lives(lims: ConsoleApp) -> None:
    assert lims.tune.widgets is not None
    lims.tune.widgets.handles["K2"].value = 0.0
    wait_until(lambda: lims.runtime.sim is not None and lims.runtime.sim.changes.waiting())
    lims.runtime.resume()
    wait_until(lambda: lims.runtime.status().fault, timeout_s=30)
    assert lims.runtime.status().paused and "diverged" in lims.runtime.status().fault
    wait_until(lambda: "Stopped" in lims.status.text.content)
    with urllib.request.urlopen(lims.url, timeout=5) as response:
        assert response.status == 200


def test_a_finished_preset_shows_its_claims_with_holds_or_fails(lims: ConsoleApp) -> None:
    """Exp 5 with PID: the claims about it are shown, judged where every run they compare has ended."""
    lims.runtime.set_speed(None)
    labels = [b.label for b in lims.presets._buttons]
    lims.run_panel.controller.value = "pid"
    wait_until(lambda: lims.runtime.spec is not None and lims.runtime.spec.controller == "pid")
    lims.presets._buttons[labels.index("exp5 · paper setting")].value = True
    wait_until(lambda: "Claims about this run" in lims.presets.claims.content)
    text = lims.presets.claims.content
    assert "✅ holds — with PID the joint keeps moving and the stick breaks" in text
    assert "needs exp5.proposed" in text  # compares with a run that has not ended yet
