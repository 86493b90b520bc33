"""A tab kept open through many runs draws the same plots as a tab opened just now.

The operator keeps one tab open while presets, resets and robot switches follow each other at
max speed; then a second tab is opened and the run paused: every chart in both tabs shows the
same time window and ends on the same sample, the one the server holds. The robot switches
happen on the Run tab, so the Presets tab's buttons are rebuilt while it is hidden: the folder
holding them must still open when the tab is shown (it once stayed 0 px high, its buttons
clipped under its border).
"""

from __future__ import annotations

import pytest
from playwright.sync_api import Browser, Page

from cdm_console.console.app import ConsoleApp

from .conftest import VIEWPORT
from .operator import choose, open_console, open_tab
from .test_console import wait_for

pytestmark = [pytest.mark.browser, pytest.mark.timeout(300)]

CHARTS = """() => Object.entries((window.__viserTestpoints || {}).uplots || {}).map(([uuid, entry]) => {
  const chart = entry.chart, x = chart.data[0], y = chart.data[1];
  return [uuid, chart.scales.x.min, chart.scales.x.max, x[x.length - 1], y[y.length - 1]];
})"""
"""Each chart the page draws: (uuid, shown x range, last sample's time and first signal), from viser's testpoint."""


def charts(page: Page, app: ConsoleApp) -> dict[str, tuple[float, ...]]:
    """The page's charts of the current run (charts still being removed are left out)."""
    assert app.charts.plots is not None
    current = {handle._impl.uuid for handle in app.charts.plots.handles}
    return {uuid: tuple(values) for uuid, *values in page.evaluate(CHARTS) if uuid in current}


def showing_the_same(tabs: list[Page], app: ConsoleApp) -> bool:
    """Every tab draws every chart of the run, over the same window, ending on the server's last sample."""
    last_t = app.runtime.history.latest_t()
    seen = [charts(tab, app) for tab in tabs]
    expected = {handle._impl.uuid for handle in app.charts.plots.handles} if app.charts.plots else set()
    if last_t is None or any(set(s) != expected for s in seen):
        return False
    first = seen[0]
    return all(
        abs(values[2] - last_t) < 1e-9 and all(abs(a - b) < 1e-9 for a, b in zip(values, first[uuid], strict=True))
        for s in seen for uuid, values in s.items()
    )


def test_a_tab_open_through_many_runs_shows_what_a_fresh_tab_shows(
        console: ConsoleApp, browser: Browser, page: Page, monkeypatch: pytest.MonkeyPatch) -> None:
    runtime = console.runtime
    resets: list[None] = []  # Reset presses the server handled: at max speed a run also starts over by itself,
    reset = runtime.reset    # often, so its t going back does not show that a press arrived
    monkeypatch.setattr(runtime, "reset", lambda: (resets.append(None), reset())[-1])
    console.run_panel.settings.handles["speed"].value = "max"  # as the page's dropdown sends it
    wait_for(lambda: runtime.speed is None)
    assert runtime.loop_at_end  # the console's default: runs start over at their end
    actions = 0
    for round_ in range(2):
        open_tab(page, "Presets")
        for name in ("exp4 · τ_m = 5", "exp5 · paper setting", "exp1 · m_load = 0.7"):
            layout = runtime.layout
            page.get_by_role("button", name=name).click()
            wait_for(lambda layout=layout: runtime.layout > layout and runtime.status().t > 0.5, timeout_s=60)
            actions += 1
        open_tab(page, "Run")
        for _ in range(2):
            pressed = len(resets)
            page.get_by_role("button", name="Reset").click()
            wait_for(lambda pressed=pressed: len(resets) > pressed, timeout_s=60)
            wait_for(lambda: runtime.status().t > 0.5, timeout_s=60)
            actions += 1
        robot = "cdsm_3dof" if round_ == 0 else "zylon_6dof"
        choose(page, "Robot", robot)
        wait_for(lambda robot=robot: runtime.spec is not None and runtime.spec.robot == robot
                 and runtime.status().t > 0.5, timeout_s=90)
        choose(page, "Robot", "lims_elbow")
        wait_for(lambda: runtime.spec is not None and runtime.spec.robot == "lims_elbow"
                 and runtime.status().t > 0.5, timeout_s=90)
        actions += 2
    assert actions >= 10
    fresh = open_console(browser, console, VIEWPORT)
    try:
        console.run_panel.buttons.value = "Pause"  # as a tab's Pause sends it (a click can land on a moving layout)
        wait_for(lambda: runtime.status().paused)
        try:
            wait_for(lambda: showing_the_same([page, fresh], console), timeout_s=60)
        except AssertionError:  # say what each tab shows
            raise AssertionError(f"server's last sample at {runtime.history.latest_t()}; the long-open tab "
                                 f"{charts(page, console)}; the fresh tab {charts(fresh, console)}") from None
    finally:
        fresh.close()
