"""The console's Sessions tab, driven from Python through its widgets on the pendulum test double."""

from __future__ import annotations

import csv
import io
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from console.conftest import load_kit, wait_until
from console.ws_client import watching

from cdm_console.console.app import ConsoleApp
from cdm_console.sessions.session import load_session
from cdm_console.sim.simulation import Snapshot


@pytest.fixture
def app(root: Path) -> Iterator[ConsoleApp]:
    """A console on the pendulum, started paused, storing sessions under the test's root."""
    console = ConsoleApp("pendulum", port=0, kit_loader=load_kit, robots=["pendulum"], apply_interval_s=0.05,
                         start_paused=True).start()
    with watching(console):  # a tab: the console draws the live run for open tabs only
        yield console
    console.stop()


def sim_time(app: ConsoleApp) -> float:
    with app.runtime.lock:
        return app.runtime.sim.t


def record(app: ConsoleApp, name: str, until_s: float, *, change_at_s: float | None = None) -> None:
    """Press Record, let the run go until `until_s` (changing kp on the way), press Stop."""
    tab = app.sessions
    tab.name.value = name
    tab.record.value = True  # click
    assert tab.writer is not None and "Stop" in tab.record.label
    app.runtime.resume()
    if change_at_s is not None:
        wait_until(lambda: sim_time(app) >= change_at_s)
        app.runtime.set_param("kp", 60.0)
    wait_until(lambda: sim_time(app) >= until_s)
    wait_until(lambda: "Recording" in tab.record_status.content)
    tab.record.value = True  # click again: stop
    app.runtime.pause()
    assert tab.writer is None and tab.record.label == "Record"


def test_record_button_saves_the_live_run_with_its_changes(app: ConsoleApp, root: Path) -> None:
    record(app, "live1", 0.8, change_at_s=0.4)
    session = load_session("live1", root)
    assert session.complete and session.meta["robot"] == "pendulum" and session.duration_s >= 0.7
    with app.runtime.lock:
        rows = app.runtime.sim.record(0)
    n = len(session.t)
    for key, values in session.columns.items():
        np.testing.assert_array_equal(values, rows[key][:n], err_msg=key)
    assert [c["name"] for c in session.param_changes] == ["kp"] and session.param_changes[0]["value"] == 60.0
    assert app.sessions.choice.value == "live1" and "complete" in app.sessions.info.content


def test_replay_draws_the_recording_and_the_scrubber_moves_it(app: ConsoleApp, root: Path) -> None:
    record(app, "r1", 1.0)
    tab = app.sessions
    drawn: list[Snapshot] = []
    original = app.scene.draw
    app.scene.draw = lambda snapshot, target: (drawn.append(snapshot), original(snapshot, target))
    tab.choice.value = "r1"
    tab.actions.value = "Load"
    replay = tab.replay
    assert replay is not None and "Replaying" in app.header.notice
    app.runtime.resume()  # the live run goes on; the scene must keep showing the recording
    target = replay.t_start + 0.6 * (replay.t_end - replay.t_start)
    frames = load_session("r1", root).frames
    # the frame recorded nearest the target (frames come at the render rate, with gaps when it stalls)
    expected = frames.snapshot(frames.index_at(target))
    assert expected.t != frames.snapshot(frames.index_at(replay.t_start)).t
    tab.timeline.value = target  # scrub
    wait_until(lambda: drawn and drawn[-1].t == expected.t)
    assert drawn[-1].joint_angles_rad == expected.joint_angles_rad
    drawn.clear()
    live_t = sim_time(app)
    wait_until(lambda: sim_time(app) > live_t + 0.3)  # the live run goes on meanwhile...
    assert all(s.t <= replay.t_end + 1e-9 for s in drawn)  # ...but none of its frames reach the scene
    assert f"t = {replay.t:.3f}" in tab.replay_status.content and not replay.playing
    tab.speed.value = 4.0
    tab.transport.value = "Play"
    wait_until(lambda: tab.timeline.value == pytest.approx(replay.t_end))  # plays to the end at 4x, the scrubber along
    assert replay.t == replay.t_end and not replay.playing
    tab.transport.value = "Back to live"
    assert tab.replay is None
    wait_until(lambda: drawn[-1].t > replay.t_end)  # the live run is drawn again


def test_overlay_adds_the_second_sessions_series(app: ConsoleApp) -> None:
    record(app, "a", 0.3)
    record(app, "b", 0.6)
    tab = app.sessions
    tab.choice.value = "a"
    tab.actions.value = "Load"
    alone = [len(handle.series) for _, handle in tab.charts.handles]
    tab.overlay_choice.value = "b"
    wait_until(lambda: tab._drawn_t is not None)
    # t, each signal twice (this session and the overlaid one), and the change marks once
    assert [len(handle.series) for _, handle in tab.charts.handles] == [2 * n - 2 for n in alone]


def test_downloads_are_the_exports(app: ConsoleApp) -> None:
    record(app, "d", 0.3)
    text = app.sessions.export_bytes("d", "csv").decode()
    header = next(csv.reader(io.StringIO(text)))
    assert header[0] == "t [s]" and "measurement.theta [-]" in header
    assert app.sessions.export_bytes("d", "mcap")[:8] == b"\x89MCAP0\r\n"


def test_reset_ends_the_recording_and_refusals_are_shown(app: ConsoleApp, root: Path) -> None:
    tab = app.sessions
    tab.name.value = "../escape"
    tab.record.value = True
    assert tab.writer is None and "invalid session name" in app.header.notice
    tab.name.value = "cut"
    tab.record.value = True
    app.runtime.resume()
    wait_until(lambda: sim_time(app) >= 0.3)
    app.runtime.reset()
    wait_until(lambda: tab.writer is None)
    assert load_session("cut", root).meta["ended_by"] == "reset"
    tab.record.value = True
    assert "already exists" in app.header.notice and tab.writer is None


def test_a_finished_run_is_not_recorded_and_an_idle_recording_is_discarded(app: ConsoleApp, root: Path) -> None:
    tab = app.sessions
    tab.name.value = "idle"
    tab.record.value = True  # the run is paused: recording waits for Play
    assert tab.writer is not None
    tab.record.value = True  # stopped before anything ran: nothing to keep
    assert tab.writer is None and "discarded" in app.header.notice and "Discarded" in tab.record_status.content
    assert not (root / "idle").exists() and "idle" not in tab.choice.options
    with app.runtime.lock:
        app.runtime.finished = True
    tab.name.value = "late"
    tab.record.value = True
    assert tab.writer is None and "not recording: the run has finished" in app.header.notice
