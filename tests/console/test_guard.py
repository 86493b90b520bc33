"""Every GUI callback goes through one guard; values a client sends are checked before they touch the run."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from cdm_console.console.app import ConsoleApp
from cdm_console.console.guard import guarded
from cdm_console.console.runtime import Runtime
from cdm_console.params import ParamError

from .conftest import wait_until


def test_the_guard_shows_a_refusal_as_itself_and_a_failure_as_what_failed() -> None:
    shown: list[tuple[str, object]] = []
    event = SimpleNamespace(client="tab")

    def refused(_: object) -> None:
        raise ParamError("tau_m = 99 is out of range")

    def broken(_: object) -> None:
        raise KeyError("gone")

    guarded(refused, lambda text, client: shown.append((text, client)), what="Changing tau_m")(event)
    guarded(broken, lambda text, client: shown.append((text, client)), what="Show links")(event)
    assert shown[0] == ("tau_m = 99 is out of range", "tab")
    assert shown[1][0].startswith("Show links failed: KeyError: 'gone'") and shown[1][1] == "tab"


def test_an_unknown_run_button_is_reported_and_the_console_goes_on(app: ConsoleApp) -> None:
    buttons = app.run_panel.buttons
    buttons.value = "Explode"  # what a hand-made websocket message can send
    wait_until(lambda: "unknown run button 'Explode'" in app.header.notice)
    buttons.value = "Start"
    wait_until(lambda: app.runtime.status().t > 0.05)


def test_a_failing_callback_reaches_the_notice_line(app: ConsoleApp, monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(**_: str) -> None:
        raise RuntimeError("kit exploded")

    monkeypatch.setattr(app.run_panel, "_switch", broken)
    app.run_panel.robot.value = "pendulum2"
    wait_until(lambda: "Switching the robot failed: RuntimeError: kit exploded" in app.header.notice)


def test_a_refusal_arriving_after_its_widgets_were_removed_is_dropped(app: ConsoleApp) -> None:
    widgets = app.tune.widgets
    assert widgets is not None
    widgets.remove()
    widgets.show("tau_m", 5.0)  # a snap-back for a widget a rebuild removed: nothing to write to
    widgets._received("tau_m", 99.0, None, True)
    assert not widgets._pending


@pytest.mark.parametrize("target", [[np.nan, 0.0, 0.0], [np.inf, 0.0, 0.0], [1e308, 0.0, 0.0], [0.0, 0.0], "abc"])
def test_a_drag_target_that_is_not_a_point_is_ignored(runtime: Runtime, target: object) -> None:
    runtime.request_drag(target)  # type: ignore[arg-type]
    for _ in range(5):
        runtime.step_once()
    assert runtime.drag_target is None and not runtime.status().fault


def test_a_drag_target_far_away_is_held_within_reach_of_the_tip(runtime: Runtime) -> None:
    runtime.step_once()
    assert runtime.frame is not None and runtime.frame.tip_world_m is not None
    runtime.request_drag(np.array([1e5, 0.0, 0.0]))
    runtime.step_once()
    assert runtime.drag_target is not None
    distance = np.linalg.norm(runtime.drag_target - np.asarray(runtime.frame.tip_world_m))
    assert distance == pytest.approx(1.0, abs=0.05)  # the runtime's reach (1 m), give or take one tick's motion
    assert not runtime.status().fault


def test_the_measured_speed_is_never_negative_across_a_loop_restart(runtime: Runtime) -> None:
    # The run looped back to t = 0.2 s inside the batch that closes a measurement begun at t = 10 s.
    runtime._rate_mark = (100.0, 10.0)
    runtime._measure_rate(100.6, 0.2)
    assert runtime.status().achieved_speed >= 0.0
    runtime._measure_rate(101.2, 0.8)  # measured from the restart on
    assert runtime.status().achieved_speed == pytest.approx(1.0)
