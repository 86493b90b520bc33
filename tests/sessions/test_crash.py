"""A recorder killed with SIGKILL leaves a session that is listed as incomplete and still opens."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from cdm_console.registry import get_kit
from cdm_console.sessions.format import chunk_paths
from cdm_console.sessions.session import list_sessions, load_session

from .fake_sim import FakeSim

REPO = Path(__file__).resolve().parents[2]
SCRIPT = Path(__file__).with_name("record_until_killed.py")


def kill_after_chunks(argv: list[str], session: Path, chunks: int = 3) -> str:
    """Start a recording process, SIGKILL it once `chunks` chunks are on disk; returns its stdout."""
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    proc = subprocess.Popen(
        [sys.executable, *argv], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env
    )
    try:
        while len(chunk_paths(session)) < chunks and proc.poll() is None:
            time.sleep(0.02)  # polling the disk, not asserting on time
        proc.send_signal(signal.SIGKILL)
        out, err = proc.communicate(timeout=30)
    finally:
        proc.kill()
    assert proc.returncode == -signal.SIGKILL, f"the recorder ended by itself ({proc.returncode}): {err[-2000:]}"
    return out


def test_killed_fake_recorder_loses_at_most_half_a_second(root: Path) -> None:
    out = kill_after_chunks([str(SCRIPT), "killed", str(root)], root / "killed")
    reached = float(out.split()[-1])  # the sim time the recorder had reached when it was killed (or later)
    [listed] = list_sessions(root)
    assert listed.name == "killed" and not listed.complete
    session = load_session("killed", root)
    assert not session.complete and session.warnings == [] and session.meta["metrics"] is None
    # A chunk is written at the first update() 0.5 s after the last and holds every row up to it: what
    # reached the disk ends less than 0.5 s plus one update's spacing (10 ticks here) before the kill.
    assert session.t[-1] > reached - 0.5 - 10 * session.meta["control_dt"]
    sim = FakeSim(duration_s=1e9)  # what was saved is exactly what the deterministic simulation produced
    for _ in range(len(session.t)):
        sim.step()
    for key, values in sim.record(0).items():
        np.testing.assert_array_equal(session.columns[key], values, err_msg=key)
    assert len(session.frames) > 0 and session.frames.t[-1] <= session.t[-1]


def test_killed_cdm_console_run_save_is_listed_incomplete_and_opens(root: Path) -> None:
    argv = ["-m", "cdm_console.cli", "run", "--robot", "lims_elbow", "--experiment", "exp1", "--save", "exp1-cut"]
    kill_after_chunks(argv, root / "exp1-cut")
    listing = subprocess.run(
        [sys.executable, "-m", "cdm_console.cli", "sessions", "list"],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(REPO)},
        check=True,
    ).stdout
    assert any(line.startswith("exp1-cut ") and "INCOMPLETE" in line for line in listing.splitlines())
    session = load_session("exp1-cut", root)
    assert not session.complete and session.warnings == [] and len(session.t) >= 1000
    np.testing.assert_allclose(np.diff(session.t), session.meta["control_dt"], rtol=1e-6)
    sim = get_kit("lims_elbow").build("exp1", "proposed")  # the saved prefix is the run itself
    for _ in range(len(session.t)):
        sim.step()
    for key, values in sim.record(0).items():
        np.testing.assert_array_equal(session.columns[key], values, err_msg=key)
