"""The researcher switches the console to the 3-DOF CDSM (paper 001) in a real browser.

The robot changes without a restart; the tab's camera moves to frame the new arm (plug tip and
both end-effector paths inside the narrow 3D view); the Tune tab shows the gains in their groups;
switching to Theorem 2 brings its gains and plots; a typed gain reaches the running controller.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from playwright.sync_api import Page

from cdm_console.console.app import ConsoleApp

from .operator import (
    choose,
    clear_notifications,
    client_of,
    open_tab,
    project,
    shown_value,
    slider,
    type_value,
    view_when,
)
from .test_console import sees, wait_for

pytestmark = [pytest.mark.browser, pytest.mark.timeout(240)]


def _running(app: ConsoleApp, robot: str, controller: str) -> bool:
    spec = app.runtime.spec
    return spec is not None and spec.robot == robot and spec.controller == controller and app.scene is not None


def test_researcher_runs_the_cdsm_charging_path(console: ConsoleApp, page: Page, screenshots: Path) -> None:
    choose(page, "Robot", "cdsm_3dof")
    wait_for(lambda: _running(console, "cdsm_3dof", "theorem1"), timeout_s=60)
    wait_for(lambda: console.runtime.status().t > 1.0, timeout_s=60)
    snap = console.runtime.frame
    assert snap is not None and len(snap.cables) == 6
    box = page.locator("canvas[data-engine]").bounding_box()
    assert box is not None
    camera = client_of(console).camera
    wait_for(lambda: np.allclose(client_of(console).camera.look_at, console.server.initial_camera.look_at, atol=1e-6))
    planned, actual = snap.paths
    for point in (snap.tip_world_m, planned.points_world_m[0], planned.points_world_m[-1], actual.points_world_m[0]):
        x, y = project(camera, np.asarray(point).ravel(), box["width"], box["height"])
        assert 0.0 < x < box["width"] and 0.0 < y < box["height"], f"{point} is outside the view at ({x}, {y})"
    view_when(page, lambda pixels: pixels.std() > 5.0)  # not blank
    clear_notifications(page)
    page.screenshot(path=screenshots / "console-cdsm.png")

    open_tab(page, "Tune")
    for group in ("High level", "Adaptation", "Robust", "Low level", "Distribution"):
        sees(page, group)
    open_tab(page, "Run")
    choose(page, "Controller", "theorem2")
    wait_for(lambda: _running(console, "cdsm_3dof", "theorem2"), timeout_s=60)
    open_tab(page, "Tune")
    eps2 = "ε₂ — robust-term layer [log₁₀]"  # ε₂ spans six decades: its slider moves in them
    type_value(page, eps2, f"{10 ** -1.3:.6g}")  # typed in its unit, shown on the slider as its exponent
    wait_for(lambda: shown_value(slider(page, eps2)) == "-1.3")
    wait_for(lambda: console.runtime.sim.high.gains["eps2"] == pytest.approx(10 ** -1.3, rel=1e-3))
    sees(page, "uncertainty bound estimate")  # the vs_hat plot of Theorem 2

    open_tab(page, "Run")
    choose(page, "Robot", "lims_elbow")  # leave the shared console as the other tests expect it
    wait_for(lambda: console.runtime.spec is not None and console.runtime.spec.robot == "lims_elbow", timeout_s=60)
