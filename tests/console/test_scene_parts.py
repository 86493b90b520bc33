"""What the scene shows for tensions, loads and obstacles (from snapshots, with no simulation behind)."""

from __future__ import annotations

import numpy as np
import pytest

from cdm_console.console.app import ConsoleApp
from cdm_console.console.cables import cable_label, segments
from cdm_console.console.colormap import LOW_RGB, OK_RGB, SLACK_RGB, legend_html, tension_rgb, tension_state
from cdm_console.sim.simulation import CableView

from .conftest import wait_until


def test_colour_map_bands() -> None:
    assert tension_rgb(0.0, 10.0, 58.0) == SLACK_RGB
    assert tension_rgb(1e-6, 10.0, 58.0) == LOW_RGB[0]
    assert tension_rgb(10.0, 10.0, 58.0) == OK_RGB[0]
    assert tension_rgb(100.0, 10.0, 58.0) == OK_RGB[-1]  # clipped above the map
    assert [tension_state(f, 10.0) for f in (0.0, 9.9, 10.0)] == ["slack", "low", "ok"]
    assert "F₀ 10 N" in legend_html(10.0, 58.0) and "58 N" in legend_html(10.0, 58.0)
    assert "translateX(-50%)\">F₀ 10 N" in legend_html(10.0, 58.0)  # centred on its mark (17 %) ...
    assert "translateX(0)\">F₀ 100 N" in legend_html(100.0, 1500.0)  # ... unless that would cover "0" (7 %)


def test_cable_labels_flag_low_and_slack_cables() -> None:
    line = np.zeros((3, 3))
    assert cable_label(CableView("F1", line, 18.8, 10.0, 58.0)) == "F1 18.8 N"
    assert cable_label(CableView("F1", line, 9.1, 10.0, 58.0)) == "F1 9.1 N < F₀"
    assert cable_label(CableView("F1", line, 0.0, 10.0, 58.0)) == "F1 0.0 N SLACK"
    assert segments(np.arange(9.0).reshape(3, 3)).shape == (2, 2, 3)


@pytest.mark.usefixtures("tab")
def test_a_load_is_hung_at_the_tip(app: ConsoleApp) -> None:
    assert app.tune.widgets is not None and app.scene is not None
    load = app.scene._props
    assert not load._ball.visible
    app.tune.widgets.handles["load_mass"].value = 1.5
    wait_until(lambda: app.runtime.sim is not None and app.runtime.sim._queued)
    app.runtime.step_once()
    app.runtime.step_once()
    wait_until(lambda: load._ball.visible)
    assert load._label.text == "load 1.5 kg"
    assert app.runtime.frame is not None
    assert load._ball.position[2] < app.runtime.frame.tip_world_m[2]  # it hangs below the tip
