"""Record then load gives back exactly what the simulation recorded."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from cdm_console.sessions.format import chunk_paths
from cdm_console.sessions.session import load_session
from cdm_console.sessions.store import SessionError
from cdm_console.sessions.writer import SessionWriter

from .fake_sim import FakeSim


@pytest.mark.parametrize("every", [1, 7])
def test_record_then_load_gives_identical_arrays(recorded, root: Path, every: int) -> None:
    sim = recorded("run1", every=every)
    session = load_session("run1", root)
    expected = sim.record(0)
    assert set(session.columns) == set(expected)
    for key, values in expected.items():
        assert session.columns[key].dtype == values.dtype, key
        np.testing.assert_array_equal(session.columns[key], values, err_msg=key)
    assert session.complete
    assert len(chunk_paths(session.path)) >= 2  # written incrementally, not once at the end


def test_metadata_holds_params_changes_and_metrics(recorded, root: Path) -> None:
    sim = recorded("run1")
    meta = yaml.safe_load((root / "run1" / "session.yaml").read_text())
    assert meta["robot"] == "fake_bot" and meta["controller"] == "p" and meta["experiment"] == "sine"
    assert meta["seed"] == 7 and meta["calibration"] == "none"
    assert meta["params"] == {"tau_m": 5.0, "kp": 40.0, "mode": "fast"}
    assert meta["param_changes"] == [{"t": pytest.approx(0.3), "name": "tau_m", "value": 2.5}]
    assert meta["metrics"] == sim.metrics()
    assert meta["package_version"] and meta["complete"] is True and meta["rows"] == 1000


def test_frames_rebuild_the_snapshots_drawn(root: Path) -> None:
    sim = FakeSim(0.2)
    writer = SessionWriter.open(sim, "frames", root=root)
    drawn = []
    for _ in range(200):
        sim.step()
        if sim.t - (drawn[-1].t if drawn else -1.0) >= 0.02 - 1e-12:
            drawn.append(sim.snapshot())
        writer.update()
    writer.close()
    frames = load_session("frames", root).frames
    assert len(frames) == len(drawn)
    for i, snap in enumerate(drawn):
        got = frames.snapshot(i)
        assert got.t == snap.t and got.joint_angles_rad == snap.joint_angles_rad
        assert got.signals == snap.signals and got.alarms == snap.alarms
        np.testing.assert_array_equal(got.tip_world_m, snap.tip_world_m)
        assert got.gauges == snap.gauges and got.tip_load_kg == snap.tip_load_kg
        np.testing.assert_array_equal(got.drag_force_world_n, snap.drag_force_world_n)
        for a, b in zip(got.obstacles, snap.obstacles, strict=True):
            assert (a.name, a.force_n, a.break_force_n, a.broken) == (b.name, b.force_n, b.break_force_n, b.broken)
            np.testing.assert_array_equal(a.points_world_m, b.points_world_m)
        for a, b in zip(got.cables, snap.cables, strict=True):
            assert (a.name, a.tension_n, a.low_limit_n, a.high_limit_n) == (
                b.name,
                b.tension_n,
                b.low_limit_n,
                b.high_limit_n,
            )
            np.testing.assert_array_equal(a.points_world_m, b.points_world_m)


def test_recording_started_mid_run_holds_only_later_rows(root: Path) -> None:
    sim = FakeSim(1.0)
    for _ in range(250):
        sim.step()
    writer = SessionWriter.open(sim, "late", root=root)
    for _ in range(100):
        sim.step()
        writer.update()
    writer.close()
    session = load_session("late", root)
    np.testing.assert_array_equal(session.t, sim.record(250)["t"])
    assert session.meta["t_start"] == pytest.approx(0.25)


def test_reset_ends_the_recording_keeping_what_was_taken(root: Path) -> None:
    sim = FakeSim(1.0)
    writer = SessionWriter.open(sim, "reset", root=root)
    for _ in range(50):
        sim.step()
        writer.update()
    before = sim.record(0)
    sim.reset()
    sim.step()
    writer.update()
    assert writer.closed
    session = load_session("reset", root)
    assert session.complete and session.meta["ended_by"] == "reset" and session.meta["metrics"] is None
    # rows are taken every 20 ms of sim time: the reset loses at most the last 20 ms
    assert 50 - 20 <= len(session.t) <= 50
    for key, values in session.columns.items():
        np.testing.assert_array_equal(values, before[key][: len(session.t)], err_msg=key)


def test_reset_between_two_updates_is_noticed(root: Path) -> None:
    sim = FakeSim(1.0)
    writer = SessionWriter.open(sim, "reset2", root=root)
    for _ in range(100):
        sim.step()
        writer.update()
    sim.reset()
    sim.set_param("kp", 10.0)
    for _ in range(150):  # the new run overtakes the old one before the writer looks again
        sim.step()
    writer.update()
    assert writer.closed and load_session("reset2", root).meta["ended_by"] == "reset"
    assert load_session("reset2", root).t[-1] <= 0.1 + 1e-9


def test_existing_name_needs_force(recorded, root: Path) -> None:
    recorded("run1", duration_s=0.1)
    with pytest.raises(SessionError, match=r"already exists.*--force"):
        SessionWriter.open(FakeSim(), "run1", root=root)
    writer = SessionWriter.open(FakeSim(0.1), "run1", root=root, force=True)
    writer.close()
    assert writer.discarded  # it recorded no row: not kept, and the old one stays (tests/sessions/test_overwrite.py)
    assert load_session("run1", root).t[-1] > 0


def test_force_never_removes_a_folder_that_is_not_a_session(root: Path) -> None:
    (root / "notes").mkdir(parents=True)
    (root / "notes" / "keep.txt").write_text("mine")
    with pytest.raises(SessionError, match="not a session"):
        SessionWriter.open(FakeSim(), "notes", root=root, force=True)
    assert (root / "notes" / "keep.txt").read_text() == "mine"


def test_frames_keep_their_cadence_when_chunks_are_written_often(root: Path) -> None:
    """A chunk due by wall time takes the rows up to now; the 20 ms frames are not thinned by it."""
    sim = FakeSim(0.5)
    writer = SessionWriter.open(sim, "often", root=root, flush_interval_s=1e-9)  # a chunk at every update
    for _ in range(round(0.5 / sim.control_dt)):
        sim.step()
        writer.update()
    writer.close()
    frames = load_session("often", root).frames
    assert np.diff(frames.t).max() <= writer.frame_interval_s + sim.control_dt + 1e-9
