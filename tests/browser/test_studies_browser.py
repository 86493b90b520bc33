"""An operator launches a 2 x 3 gain grid from the Studies tab, watches its cells fill, and loads one into the live run.

Debian's Chromium driven by Playwright against the LIMS console (switched to the 6 s Exp 2 to keep
the runs short); the study runs on a real LocalCluster in the background while the live run goes on.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path

import pytest
from console.conftest import wait_until
from playwright.sync_api import Browser, expect

from cdm_console.console.app import ConsoleApp
from cdm_console.studies import store
from cdm_console.studies.summary import summarise

from .conftest import VIEWPORT
from .operator import choose, clear_notifications, open_console, open_tab

pytestmark = [pytest.mark.browser, pytest.mark.timeout(400)]

#: A loaded 2-core machine starts a Dask worker and runs six short runs slowly: wait generously.
STUDY_TIMEOUT_S = 300


@pytest.fixture(scope="module")
def studies_console(tmp_path_factory: pytest.TempPathFactory) -> Iterator[ConsoleApp]:
    """The LIMS console on Exp 2 with a private sessions folder."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("CDM_CONSOLE_SESSIONS", str(tmp_path_factory.mktemp("sessions")))
        app = ConsoleApp("lims_elbow", port=0, experiment="exp2").start()
        yield app
        app.stop()


def fill(page, label: str, text: str) -> None:
    """Type into a text field of the form."""
    row = page.locator("label").filter(has_text=re.compile(f"^{re.escape(label)}$")).first.locator("xpath=../../..")
    row.locator("input").fill(text)
    row.locator("input").press("Enter")


def test_launch_grid_watch_cells_fill_and_load_one(studies_console: ConsoleApp, browser: Browser,
                                                   screenshots: Path) -> None:
    app = studies_console
    tab = app.studies
    page = open_console(browser, app, VIEWPORT)
    open_tab(page, "Studies")
    choose(page, "Parameter 1", "tau_m")
    fill(page, "Range 1", "3:7:3")
    choose(page, "Parameter 2", "kbar")
    fill(page, "Range 2", "40,60")
    wait_until(lambda: (tab.param1.value, tab.range1.value, tab.param2.value, tab.range2.value)
               == ("tau_m", "3:7:3", "kbar", "40,60"))
    page.get_by_role("button", name="Grid").click()

    # the empty cells appear at once, then fill in as rows arrive
    expect(page.get_by_text(re.compile(r"of 6 runs"))).to_be_visible(timeout=30_000)
    wait_until(lambda: not tab.running, timeout_s=STUDY_TIMEOUT_S)
    expect(page.get_by_text(re.compile(r"6 of 6 runs, 0 failed"))).to_be_visible(timeout=30_000)
    table = page.locator("table").filter(has_text="kbar \\ tau_m")
    cells = table.locator("td")
    expect(cells).to_have_count(8, timeout=30_000)
    numbers = cells.all_inner_texts()[1:4] + cells.all_inner_texts()[5:8]
    assert all(re.fullmatch(r"[0-9.e+-]+( ✗)?", n) for n in numbers), numbers
    spec = store.load_spec(tab.spec.name)
    assert [a.name for a in spec.axes] == ["tau_m", "kbar"] and spec.experiment == "exp2"
    assert len(store.load_rows(tab.spec.name)) == 6
    clear_notifications(page)
    page.screenshot(path=str(screenshots / "console-studies.png"))

    # click the cell tau_m = 5, kbar = 60: the live run (running again, looping) takes both values
    app.runtime.loop_at_end = True
    app.runtime.reset()
    app.runtime.resume()
    group = page.locator("label").filter(has_text=re.compile(r"^kbar = 60$")).first.locator("xpath=../../..")
    group.get_by_role("button", name="5", exact=True).click()
    expect(page.get_by_text("Loaded into the live run: tau_m = 5, kbar = 60")).to_be_visible(timeout=30_000)
    wait_until(lambda: app.runtime.sim.params["tau_m"] == 5.0 and app.runtime.sim.params["kbar"] == 60.0,
               timeout_s=60)

    # the study is stored and can be reopened
    assert tab.stored.options == (tab.spec.name,)
    page.close()


def test_tune_one_gain_and_load_the_best_point(studies_console: ConsoleApp, browser: Browser) -> None:
    """A 4-run tuning of A (run 0 is the robot file's A) under a constraint; its best point goes into the live run."""
    app = studies_console
    tab = app.studies
    page = open_console(browser, app, VIEWPORT)
    open_tab(page, "Studies")
    choose(page, "Parameter 1", "A")
    fill(page, "Range 1", "300:1500")
    choose(page, "Parameter 2", "(none)")
    fill(page, "Tuning budget (runs)", "4")
    fill(page, "Objective", "mae_deg")
    fill(page, "Constraints", "tau_exceed_s == 0")
    wait_until(lambda: (tab.param1.value, tab.range1.value, tab.param2.value, tab.budget.value, tab.objective.value,
                        tab.constraints.value) == ("A", "300:1500", "(none)", "4", "mae_deg", "tau_exceed_s == 0"))
    page.get_by_role("button", name="Tune").click()
    expect(page.get_by_text(re.compile(r"\(tune\): \d of 4 runs"))).to_be_visible(timeout=30_000)
    wait_until(lambda: not tab.running, timeout_s=STUDY_TIMEOUT_S)
    expect(page.get_by_text(re.compile(r"4 of 4 runs, 0 failed"))).to_be_visible(timeout=30_000)
    rows = store.load_rows(tab.spec.name)
    best = summarise(tab.spec, rows).best
    assert len(rows) == 4 and rows[0]["param.A"] == 766.6 and best is not None
    expect(page.get_by_text(re.compile(rf"best mae_deg = {best['metric.mae_deg']:.4g} at run {best['run']}")))\
        .to_be_visible(timeout=30_000)

    clear_notifications(page)
    app.runtime.loop_at_end = True
    app.runtime.reset()
    app.runtime.resume()
    page.get_by_role("button", name="Load the best point").click()
    expect(page.get_by_text(f"Loaded into the live run: A = {best['param.A']:g}")).to_be_visible(timeout=30_000)
    wait_until(lambda: app.runtime.sim.params["A"] == best["param.A"], timeout_s=60)
    page.close()
