"""The two example plug-ins in a real browser: the computed-torque controller and the planar arm, tuned live.

Both come from `examples/` (installed by the README's test command), through entry points only.
"""

from __future__ import annotations

import re
from collections.abc import Callable

import pytest
from playwright.sync_api import Locator, Page
from playwright.sync_api import TimeoutError as PlaywrightTimeout

from cdm_console.console.app import ConsoleApp

from .operator import choose, open_tab, ran_on, type_value, view_when
from .test_console import sees, wait_for

pytestmark = [pytest.mark.browser, pytest.mark.timeout(240)]


def _running(app: ConsoleApp, robot: str, controller: str) -> bool:
    spec = app.runtime.spec
    return spec is not None and spec.robot == robot and spec.controller == controller and app.scene is not None


def _label(page: Page, text: str) -> Locator:
    return page.locator("label").filter(has_text=re.compile(f"^{re.escape(text)}$")).first


def _choose_until(page: Page, label: str, option: str, done: Callable[[], bool]) -> None:
    """Pick `option` until `done()`: a freshly opened tab may redraw its panel once (as an operator would, retry)."""
    for _ in range(3):
        try:
            _label(page, label).wait_for(timeout=60_000)
            choose(page, label, option)
        except PlaywrightTimeout:
            continue
        wait_for(done, timeout_s=60)
        return
    raise AssertionError(f"could not choose {label} = {option}")


def test_the_example_controller_and_robot_are_chosen_and_tuned_live(console: ConsoleApp, page: Page) -> None:
    """One tab, as an operator would: the plug-in controller on the LIMS elbow, then the plug-in robot."""
    _choose_until(page, "Controller", "computed_torque", lambda: _running(console, "lims_elbow", "computed_torque"))
    open_tab(page, "Tune")
    sees(page, "computed_torque · exp1")
    type_value(page, "Natural frequency of the nominal error dynamics [rad/s]", "60")
    wait_for(lambda: console.runtime.sim.controller.kp == pytest.approx(3600.0))  # Kp = wn², at the next tick
    wait_for(ran_on(console, 0.2))  # and the run goes on with it

    open_tab(page, "Run")
    choose(page, "Robot", "planar_arm")
    wait_for(lambda: _running(console, "planar_arm", "pd_gravity"), timeout_s=60)
    if not console.runtime.loop_at_end:  # a 4 s run: keep it running while tuning (the console's default)
        page.locator("label").filter(has_text="Loop at end").click()
    wait_for(lambda: console.runtime.loop_at_end)
    wait_for(lambda: console.runtime.status().t > 0.5, timeout_s=60)
    snap = console.runtime.frame
    assert snap is not None and len(snap.cables) == 4 and min(c.tension_n for c in snap.cables) > 0.0
    view_when(page, lambda pixels: pixels.std() > 5.0)  # not blank
    open_tab(page, "Tune")
    for group in ("joint loop", "cable loop", "trajectory", "plant truth"):
        sees(page, group)
    type_value(page, "K_p1 — gain of joint 1 [N·m/rad]", "80")
    wait_for(lambda: console.runtime.sim.controller.kp[0] == pytest.approx(80.0))

    open_tab(page, "Run")  # leave the shared console as the other tests expect it (Loop at end stays on)
    choose(page, "Robot", "lims_elbow")
    wait_for(lambda: _running(console, "lims_elbow", "proposed"), timeout_s=60)
