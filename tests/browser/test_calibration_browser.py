"""A technician walks both calibration wizards in Chromium; the saved calibrations are then checked on disk.

While a step moves the rig (the live run stays paused), the page's 3D scene and its main plots
must move with the rig: the poses the browser holds for the robot's nodes take new values, the 3D
view's pixels change, and a main chart's newest sample moves on in time and value.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path

import pytest

from cdm_console.calibration import store
from cdm_console.console.app import ConsoleApp
from cdm_console.sessions.store import ROOT_ENV

from .operator import canvas_pixels, changed_fraction, open_console, text_box, view_when

playwright = pytest.importorskip("playwright.sync_api")
CHROMIUM = Path("/usr/bin/chromium")
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
pytestmark = [pytest.mark.browser, pytest.mark.skipif(not CHROMIUM.exists(), reason="needs Debian's chromium")]


MOVING = """n => {
  const seen = (window.__cdmRigSeen ??= {poses: new Set(), charts: {}});
  const poses = Object.entries(window.__viserMutable?.nodePoseData ?? {});
  seen.poses.add(poses.filter(([name]) => name.startsWith("/robot/")).map(([, p]) => p.wxyz.join()).join(";"));
  let plotted = false;
  for (const [uuid, {chart}] of Object.entries(window.__viserTestpoints?.uplots ?? {})) {
    if (chart.series[chart.series.length - 1].label !== "parameter changes") continue;  // not a main plot
    const x = chart.data[0], y = chart.data[1], last = x.length - 1;
    const mine = (seen.charts[uuid] ??= {t: new Set(), y: new Set()});
    if (last >= 0) { mine.t.add(x[last]); mine.y.add(y[last]); }
    plotted ||= mine.t.size >= n && mine.y.size >= n;
  }
  return seen.poses.size >= n && plotted;
}"""
"""In the page: whether the robot's node poses took `n` values and one main chart's newest sample `n` times and
values since the watch started (each call adds what the page holds now)."""


@pytest.fixture
def app(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[ConsoleApp]:
    """The console on the LIMS elbow (its live run paused) with a private sessions root."""
    monkeypatch.setenv(ROOT_ENV, str(tmp_path))
    console = ConsoleApp("lims_elbow", port=0, start_paused=True).start()
    yield console
    console.stop()


@pytest.fixture
def page(app: ConsoleApp) -> Iterator[object]:
    """The console open in Chromium on its Calibrate tab."""
    with playwright.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        # Once the page is up (a tab clicked while the page still loads could wait on it for good).
        tab = open_console(browser, app, {"width": 1400, "height": 1000})
        tab.get_by_role("tab", name="Calibrate").click(timeout=30_000)
        yield tab
        browser.close()


def watch_the_rig_move(page: object, app: ConsoleApp, live_view: object | None) -> None:
    """While a step moves the rig, the page's scene and main plots move with it (the live run stands still).

    `live_view`: the 3D view's pixels before the step, or None not to compare them.
    """
    live = app.runtime.status()
    assert live.paused
    page.evaluate("() => { delete window.__cdmRigSeen; }")
    page.wait_for_function(MOVING, arg=3, polling=50, timeout=60_000)
    if live_view is not None:
        view_when(page, lambda pixels: changed_fraction(live_view, pixels) > 0.01)
    assert app.runtime.status().t == live.t  # what moved was the rig, not the live run


def walk_wizard(page: object, app: ConsoleApp, *, load_kg: float | None = None, max_clicks: int = 40) -> list[str]:
    """Press Next whenever the current step allows it, entering the load when asked; returns the step titles.

    Each step that moves the rig is watched in the page while it moves (`watch_the_rig_move`).
    """
    expect = playwright.expect
    titles: list[str] = []
    step = page.get_by_text(re.compile(r"^Step \d+ of \d+"))
    button = page.get_by_role("button", name=re.compile(r"^(Next|Save)$"))
    live_view = canvas_pixels(page)  # the paused live run, before anything moves
    for _ in range(max_clicks):
        title = step.inner_text()
        if re.search(r"Slow motion test|Push toward", title):
            expect(page.get_by_text("show the calibration rig")).to_be_visible(timeout=30_000)
            watch_the_rig_move(page, app, live_view)
            live_view = None  # the pixels are compared once: the rig stands elsewhere than the live run
        expect(button).to_be_enabled(timeout=60_000)
        title = step.inner_text()
        titles.append(title)
        if "Hang the known load" in title and load_kg is not None:
            field = text_box(page, "Known load (kg)")
            field.fill(str(load_kg))
            field.press("Enter")
            expect(page.get_by_text(f"Known load used: {load_kg:g} kg")).to_be_visible(timeout=20_000)
        saving = "Save and activate" in title
        if saving:
            expect(button).to_have_text("Save")
        button.click()
        if saving:
            expect(page.get_by_text(re.compile(r"Done: saved calibration"))).to_be_visible(timeout=20_000)
            return titles
        expect(step).not_to_have_text(title, timeout=20_000)
    raise AssertionError(f"the wizard did not finish: {titles}")


def test_technician_calibrates_fkin_then_the_zero_offset(app: ConsoleApp, page: object, tmp_path: Path) -> None:
    expect = playwright.expect
    page.get_by_role("button", name="Start").click()
    fkin_titles = walk_wizard(page, app, load_kg=0.8)
    assert [t.split(": ", 1)[1] for t in fkin_titles] == [
        "Prepare the rig", "Slow motion test 1 (no load)", "Hang the known load",
        "Slow motion test 2 (known load)", "Fit f_kin", "Save and activate"]
    fkin_id = store.active_id("lims_elbow", root=tmp_path)
    assert fkin_id is not None and fkin_id.endswith("fkin")
    expect(page.get_by_text(re.compile(f"Active calibration: {fkin_id}"))).to_be_visible(timeout=10_000)
    fkin = store.load("lims_elbow", fkin_id, root=tmp_path)
    assert fkin.summary["known_load_kg"] == 0.8
    assert {"sweep_unloaded.q_m", "sweep_loaded.theta", "fit.eta0", "table.fbar_rad"} <= set(fkin.arrays())
    page.get_by_role("button", name="Use it in the live run").click()  # offered at Save
    expect(page.get_by_text(re.compile(f"live run's controller uses: {fkin_id}"))).to_be_visible(timeout=30_000)
    expect(page.get_by_role("button", name="Use it in the live run")).to_be_hidden(timeout=10_000)

    page.get_by_label("Procedure").click()
    page.get_by_role("option", name="Zero offset").click()
    page.get_by_role("button", name="Start").click()
    zero_titles = walk_wizard(page, app)
    assert sum("Compare |u|" in t for t in zero_titles) >= 1 and "Save and activate" in zero_titles[-1]
    zero_id = store.active_id("lims_elbow", root=tmp_path)
    assert zero_id is not None and zero_id != fkin_id
    expect(page.get_by_text(re.compile(f"Active calibration: {zero_id}"))).to_be_visible(timeout=10_000)
    zero = store.load("lims_elbow", zero_id, root=tmp_path).summary
    assert zero["parent"] == fkin_id and zero["converged"] is True
    assert 5.0 * zero["simulation_truth"]["fkin_max_error_mm"] <= zero["simulation_truth"]["ideal_max_error_mm"]

    page.get_by_label("Live run uses").click()
    page.get_by_role("option", name="latest").click()
    expect(page.get_by_text(re.compile(f"live run's controller uses: {zero_id}"))).to_be_visible(timeout=20_000)
