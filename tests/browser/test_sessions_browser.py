"""An operator records a run in the browser, replays it, scrubs the timeline and downloads it.

Debian's Chromium driven by Playwright against the LIMS console; every step acts on the page as
a person would (tab, typed name, buttons, a click on the timeline) and checks the effect on the
server: the stored session, the replay position and the frame drawn in the 3D scene.
"""

from __future__ import annotations

import csv
import re
from collections.abc import Iterator
from pathlib import Path

import pytest
from console.conftest import wait_until
from playwright.sync_api import Browser, Page, expect

from cdm_console.console.app import ConsoleApp
from cdm_console.sessions.session import load_session
from cdm_console.sim.simulation import Snapshot

from .conftest import VIEWPORT
from .operator import canvas_pixels, changed_fraction, choose, open_console, open_tab, slider, view_when, widget_id

pytestmark = [pytest.mark.browser, pytest.mark.timeout(240)]


@pytest.fixture(scope="module")
def sessions_root(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A private sessions folder for this module (the console reads $CDM_CONSOLE_SESSIONS)."""
    with pytest.MonkeyPatch.context() as patch:
        root = tmp_path_factory.mktemp("sessions")
        patch.setenv("CDM_CONSOLE_SESSIONS", str(root))
        yield root


@pytest.fixture(scope="module")
def lims_console(sessions_root: Path) -> Iterator[ConsoleApp]:
    """The console as `cdm-console serve` starts it (LIMS elbow, Experiment 1), on a free port."""
    app = ConsoleApp("lims_elbow", port=0).start()
    yield app
    app.stop()


def replay_time_shown(page: Page) -> float:
    """The replay position the Replay folder shows ('t = 1.234 s of …')."""
    text = page.get_by_text(re.compile(r"t = [0-9.]+ s of")).first.inner_text()
    return float(re.search(r"t = ([0-9.]+) s of", text).group(1))


def test_record_replay_scrub_and_download(lims_console: ConsoleApp, browser: Browser, sessions_root: Path,
                                          screenshots: Path) -> None:
    app = lims_console
    tab = app.sessions
    page = open_console(browser, app, VIEWPORT)
    open_tab(page, "Run")  # hold the experiment at t = 0 (it may have run to its end meanwhile)
    page.get_by_role("button", name="Pause").click()
    page.get_by_role("button", name="Reset").click()
    wait_until(lambda: app.runtime.status().paused and app.runtime.status().t < 0.01)

    # Arm a recording named by the operator, then run at 5x for six seconds of sim time (θ rises ~10°).
    open_tab(page, "Sessions")
    name_row = page.locator("label").filter(has_text="Name").first.locator("xpath=../../..")
    name_row.locator("input").fill("browser-run")
    wait_until(lambda: tab.name.value == "browser-run")
    page.get_by_role("button", name="Record").click()
    expect(page.get_by_text(re.compile(r"Recording browser-run — [0-9.]+ s"))).to_be_visible(timeout=20_000)
    open_tab(page, "Run")
    choose(page, "Speed — sim time per wall second", "5")
    page.get_by_role("button", name="Start").click()
    wait_until(lambda: tab.writer is not None and tab.writer.elapsed_s >= 6.0, timeout_s=60)
    open_tab(page, "Sessions")
    page.get_by_role("button", name="Stop recording").click()
    expect(page.get_by_text("Saved browser-run")).to_be_visible(timeout=20_000)
    session = load_session("browser-run", sessions_root)
    assert session.complete and session.duration_s >= 6.0 and session.meta["experiment"] == "exp1"

    # Load it: the scene now shows the recording; play it at 2x.
    drawn: list[Snapshot] = []
    original = app.scene.draw
    app.scene.draw = lambda snapshot, target: (drawn.append(snapshot), original(snapshot, target))
    page.get_by_role("button", name="Load").click()
    expect(page.get_by_text(re.compile("Replaying session browser-run"))).to_be_visible(timeout=20_000)
    speed = slider(page, "Speed (×)")  # its number box is hidden: the keyboard moves it, 0.1 a press
    speed.focus()
    for _ in range(10):
        speed.press("ArrowRight")
    wait_until(lambda: tab.replay is not None and tab.replay.speed == 2.0)
    page.get_by_role("button", name="Play").click()
    wait_until(lambda: replay_time_shown(page) > tab.replay.t_start + 0.5, timeout_s=30)
    page.get_by_role("button", name="Pause").click()
    wait_until(lambda: not tab.replay.playing)
    page.screenshot(path=screenshots / "sessions_replay.png")

    # Scrub: click a quarter of the way along the timeline, then three quarters.
    track = page.locator(f'[id="{widget_id(page, "Time (s)")}"] .mantine-Slider-trackContainer').bounding_box()
    views, poses = [canvas_pixels(page)], []
    for fraction in (0.25, 0.75):
        page.mouse.click(track["x"] + fraction * track["width"], track["y"] + track["height"] / 2)
        replay = tab.replay
        expected_t = replay.t_start + fraction * (replay.t_end - replay.t_start)
        wait_until(lambda: abs(replay.t - expected_t) < 0.1 * (replay.t_end - replay.t_start))  # noqa: B023
        wait_until(lambda: drawn and drawn[-1].t == session.frames.snapshot(session.frames.index_at(replay.t)).t)  # noqa: B023
        expect(page.get_by_text(f"t = {replay.t:.3f} s of")).to_be_visible(timeout=20_000)
        # the scene shows the recorded pose of the time the slider settled on (it may move once more)
        wait_until(lambda: drawn[-1].joint_angles_rad
                   == session.frames.snapshot(session.frames.index_at(replay.t)).joint_angles_rad)  # noqa: B023
        frame = session.frames.snapshot(session.frames.index_at(replay.t))
        poses.append(frame.joint_angles_rad)
        # the browser draws the new pose: the view moves away from the one before this scrub
        views.append(view_when(page, lambda pixels: changed_fraction(views[-1], pixels) > 0.0005))
    assert poses[0] != poses[1]

    # Download the CSV from the browser: one header row with units.
    with page.expect_download(timeout=30_000) as download_info:
        page.get_by_role("button", name="CSV").click()
    path = download_info.value.path()
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0][0] == "t [s]" and "measurement.theta [rad]" in rows[0] and len(rows) == 1 + len(session.t)

    page.get_by_role("button", name="Back to live").click()
    wait_until(lambda: tab.replay is None)
    page.close()
