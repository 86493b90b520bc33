"""A new operator at the console, in a real browser: Debian's Chromium driven by Playwright.

Each step acts on the page the way a person would (tabs, slider keys, typed values, dropdowns,
buttons, a mouse drag in the 3D view) and checks the effect in the running simulation itself.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from playwright.sync_api import Browser, Page

from cdm_console.console.app import ConsoleApp
from cdm_console.console.runtime import Runtime

from .operator import (
    caught_up,
    changed_fraction,
    choose,
    clear_notifications,
    client_of,
    grab,
    open_console,
    open_tab,
    project,
    pull,
    ran_on,
    shown_value,
    slider,
    text_box,
    type_value,
    view_when,
)

pytestmark = [pytest.mark.browser, pytest.mark.timeout(240)]


def wait_for(condition: Callable[[], object], timeout_s: float = 20.0) -> None:
    """Poll until `condition()` is truthy (a bound, never a timing assertion)."""
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError("condition not reached in time")
        time.sleep(0.05)


def sees(page: Page, text: str, timeout_s: float = 30.0) -> None:
    """The page shows `text` somewhere visible."""
    page.get_by_text(text).first.wait_for(state="visible", timeout=1000 * timeout_s)


def check_robot_rendered(page: Page, app: ConsoleApp, screenshots: Path) -> None:
    """The 3D view is not blank, and hiding the links changes a good part of it: the robot is drawn."""
    assert app.scene is not None
    wait_for(lambda: app.scene is not None and app.scene.frames_drawn > 10)
    with_links = view_when(page, lambda pixels: pixels.std() > 5.0)  # not blank
    clear_notifications(page)
    page.screenshot(path=screenshots / "console.png")
    page.locator("label").filter(has_text="Show links").click()
    view_when(page, lambda pixels: changed_fraction(with_links, pixels) > 0.005)  # hiding the links shows
    page.locator("label").filter(has_text="Show links").click()


def held(runtime: Runtime) -> bool:
    """The link has settled on the held angle (a second into the run, within 0.5° of θ_d)."""
    rows = runtime.sim.record() if runtime.sim is not None else {"t": []}
    return len(rows["t"]) > 0 and rows["t"][-1] > 1.0 and \
        abs(rows["measurement.theta"][-1] - rows["reference.theta_d"][-1]) < np.radians(0.5)


def test_operator_journey(console: ConsoleApp, page: Page, screenshots: Path) -> None:
    runtime = console.runtime
    assert runtime.spec is not None and (runtime.spec.experiment, runtime.spec.controller) == ("exp1", "proposed")
    check_robot_rendered(page, console, screenshots)
    tops = {round(page.get_by_role("tab", name=name, exact=True).bounding_box()["y"])
            for name in ("Run", "Tune", "Presets", "Sessions", "Calibrate", "Studies", "Status")}
    assert len(tops) == 1, "the control panel's tab bar wraps"  # its width is fixed: the same at 1600 px
    # It keeps running for the rest of the visit (Loop at end is on from the start); start from t = 0.
    assert runtime.loop_at_end and page.get_by_label("Loop at end").is_checked()
    page.get_by_role("button", name="Reset").click()
    wait_for(lambda: runtime.status().t < 1.0 and not runtime.status().finished)

    # τ_m: move the slider with the keyboard, then type a value; the run uses the new bound.
    open_tab(page, "Tune")
    tau_m = "τ_m — joint-torque bound [N·m]"
    thumb = slider(page, tau_m)
    thumb.hover()  # hovering the control shows its range and code name (as the tab's intro says)
    sees(page, "Code name tau_m (CLI: --set tau_m=…)")
    thumb.focus()
    for _ in range(5):
        thumb.press("ArrowRight")
    wait_for(lambda: runtime.sim is not None and runtime.sim.params["tau_m"] == pytest.approx(14.3))
    wait_for(lambda: runtime.sim is not None and runtime.sim.record()["command.tau_m"][-1] == pytest.approx(14.3))
    sees(page, "[-14.30, +14.30]")
    wait_for(lambda: shown_value(thumb) == "14.3")  # the value is written on the thumb
    type_value(page, tau_m, "5")
    wait_for(lambda: runtime.sim is not None and runtime.sim.params["tau_m"] == 5.0)
    sees(page, "[-5.00, +5.00]")
    page.screenshot(path=screenshots / "console-tune.png")

    # An out-of-range typed value is refused with the range, and nothing changes.
    type_value(page, tau_m, "99")
    sees(page, "tau_m = 99 is out of range [0.5, 20] N·m")
    wait_for(lambda: shown_value(thumb) == "5")
    assert runtime.sim is not None and runtime.sim.params["tau_m"] == 5.0

    # Typed as text ("Type a value"), garbage is refused quoting what was typed; a number applies.
    typed = text_box(page, "Typed value")
    for garbage in ("1e308", "5,5", "abc", "NaN", ""):
        typed.fill(garbage)
        typed.press("Enter")
        sees(page, f'Refused "{garbage}" typed for {tau_m}')
        assert runtime.sim is not None and runtime.sim.params["tau_m"] == 5.0
    typed.fill("7.5")
    typed.press("Enter")
    wait_for(lambda: runtime.sim is not None and runtime.sim.params["tau_m"] == 7.5)
    wait_for(lambda: shown_value(thumb) == "7.5")  # the slider follows
    typed.fill("5")
    page.get_by_role("button", name="Set").click()
    wait_for(lambda: runtime.sim is not None and runtime.sim.params["tau_m"] == 5.0)
    sees(page, "Marked: τ_m — joint-torque bound → 5 at")  # the live plots mark the change (dashed line)

    # Pause stops sim time; Start resumes it.
    open_tab(page, "Run")
    page.get_by_role("button", name="Pause").click()
    wait_for(lambda: runtime.status().paused)
    sees(page, "paused")
    t_paused, ticks_paused = runtime.status().t, runtime.status().ticks
    passes = runtime.passes
    wait_for(lambda: runtime.passes >= passes + 3)  # the run thread looked at the clock again, and again
    assert runtime.status().t == t_paused and runtime.status().ticks == ticks_paused
    resumed = ran_on(console, 0.2)  # in ticks: paused near its end, the run reaches it and starts over
    page.get_by_role("button", name="Start").click()
    wait_for(resumed)

    # Switch controller from the page; the operator's τ_m comes along; then back.
    choose(page, "Controller", "pid")
    wait_for(lambda: runtime.spec is not None and runtime.spec.controller == "pid")
    assert runtime.sim is not None and runtime.sim.params["tau_m"] == 5.0
    open_tab(page, "Tune")
    sees(page, "pid · exp1")
    open_tab(page, "Run")
    choose(page, "Controller", "proposed")
    wait_for(lambda: runtime.spec is not None and runtime.spec.controller == "proposed")

    # Hold the link still (trajectory → hold), then drag the tip handle: θ leaves θ_d while |τ̂|
    # stays within τ_m, and the status reacts.
    open_tab(page, "Tune")
    choose(page, "Reference shape", "hold")
    wait_for(lambda: runtime.sim is not None and runtime.sim.params["trajectory"] == "hold")
    open_tab(page, "Run")
    page.locator("label").filter(has_text="Loop at end").click()  # keep this run's record whole
    wait_for(lambda: not runtime.loop_at_end)
    choose(page, "Speed — sim time per wall second", "0.5")  # and slow down to watch the pull
    wait_for(lambda: runtime.speed == 0.5)
    page.get_by_role("button", name="Reset").click()
    wait_for(lambda: runtime.status().t < 1.0)
    open_tab(page, "Status")
    sees(page, "No alarms")
    wait_for(lambda: held(runtime))
    caught_up(page, console)  # and the view shows it there
    assert runtime.frame is not None and runtime.frame.tip_world_m is not None
    tip = np.asarray(runtime.frame.tip_world_m)
    handle = tip + 0.008 * tip / np.linalg.norm(tip)  # the ball's outer half, clear of the link's end
    canvas = page.locator("canvas[data-engine]").bounding_box()
    assert canvas is not None
    u, v = project(client_of(console).camera, handle, canvas["width"], canvas["height"])
    at = (canvas["x"] + u, canvas["y"] + v)
    first_row = len(runtime.sim.record()["t"]) if runtime.sim is not None else 0
    assert runtime.status().t < 8.0, "too late in the run to drag for long"
    grab(page, at, lambda: runtime.drag_target is not None)
    pull(page, (at[0], at[1] + 10.0), (0.0, 150.0), seconds=1.5)
    wait_for(lambda: runtime.frame is not None and runtime.frame.alarms)
    sees(page, "Alarms")
    page.get_by_text(re.compile(r"Pulling the tip with \d+\.\d N")).first.wait_for(state="visible", timeout=20_000)
    page.screenshot(path=screenshots / "console-drag.png")
    assert runtime.sim is not None
    rows = runtime.sim.record(first_row)  # while the tip is pulled (the release is a new, abrupt disturbance)
    page.mouse.up()
    wait_for(lambda: runtime.drag_target is None)
    error_deg = np.degrees(np.abs(rows["measurement.theta"] - rows["reference.theta_d"]))
    assert error_deg.max() > 3.0, f"θ stayed within {error_deg.max():.2f}° of θ_d"
    # σ is held at τ_m; τ̂ (the cables' torque) follows it through the drive's position loop, so a
    # pull faster than that loop lags puts τ̂ slightly out (0.4 % once at load 11), as in Exp 4 at
    # τ_m = 3 N·m.
    assert np.abs(rows["measurement.tau_hat"]).max() <= 5.0 * 1.05, "|τ̂| left the bound τ_m = 5 N·m"

    # A gain that makes the cable loop diverge: the run stops itself and says why; the page lives on.
    open_tab(page, "Run")
    choose(page, "Speed — sim time per wall second", "1")
    page.get_by_role("button", name="Reset").click()  # (the dragged run may have reached its end by now)
    wait_for(lambda: runtime.status().t < 5.0 and not runtime.status().finished)
    open_tab(page, "Tune")
    k2_label = "K₂ — cable-loop velocity gain [N·m·s/rad]"
    k2 = slider(page, k2_label)
    type_value(page, k2_label, "0")
    # two steps, so that a failure says which one: the typed gain reaching the run, then the run stopping itself
    wait_for(lambda: runtime.sim is not None and (runtime.sim.params["K2"] == 0.0 or runtime.status().fault), 60.0)
    wait_for(lambda: "diverged" in runtime.status().fault, 60.0)
    open_tab(page, "Status")
    sees(page, "Stopped")
    sees(page, "diverged")
    sees(page, "It followed K₂ — cable-loop velocity gain = 0.0")  # the notice names the change before it
    # Restore K₂ (Reset alone would keep the bad gain), then start again.
    open_tab(page, "Tune")
    choose(page, "Restore", k2_label)
    page.get_by_role("button", name="Restore defaults").click()
    wait_for(lambda: console.tune.widgets is not None and console.tune.widgets.values["K2"] == 1.06)
    wait_for(lambda: shown_value(k2) == "1.06")
    open_tab(page, "Run")
    page.get_by_role("button", name="Reset").click()
    wait_for(lambda: not runtime.status().fault)
    assert runtime.sim is not None and runtime.sim.params["K2"] == 1.06
    page.get_by_role("button", name="Start").click()
    t_restart = runtime.status().t
    wait_for(lambda: runtime.status().t > t_restart + 0.3 and not runtime.status().fault)


def test_two_tabs_steer_one_run_and_closing_one_does_not_disturb_it(console: ConsoleApp, browser: Browser,
                                                                      page: Page) -> None:
    runtime = console.runtime
    assert console.server is not None
    runtime.load("lims_elbow", "exp1", "proposed")  # a fresh run, whatever the previous test left
    console.run_panel.loop.value = True  # opening tabs takes a while here; keep the run going meanwhile
    runtime.resume()
    tabs_before = len(console.server.get_clients())
    second = open_console(browser, console, {"width": 900, "height": 600})  # a second, smaller window
    wait_for(lambda: console.server is not None and len(console.server.get_clients()) == tabs_before + 1)
    second.get_by_role("button", name="Pause").click()
    wait_for(lambda: runtime.status().paused)
    sees(page, "paused")
    second.close()
    wait_for(lambda: console.server is not None and len(console.server.get_clients()) == tabs_before)
    resumed = ran_on(console, 0.3)
    page.get_by_role("button", name="Start").click()
    wait_for(resumed)
    sees(page, "running at")
    assert not runtime.status().fault
