"""Ctrl-C stops a study cleanly: exit 130, the finished rows kept, and `study resume` runs only the rest."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

from cdm_console.studies import store

from .conftest import results

#: 30 runs of the 18 s Exp 1 on one worker: seconds of work left when the first row lands.
ARGS = ["study", "grid", "--name", "long", "--experiment", "exp1", "--vary", "tau_m=3:8:6", "--vary", "kbar=40:80:5",
        "--workers", "1", "--quiet"]
TIMEOUT_S = 240


def _ctrl_c_as_in_a_terminal() -> None:
    """In the child: SIGINT back to its default, as a terminal's command has it. A suite started in the background
    of a shell without job control inherits SIGINT ignored, and Python then leaves it ignored."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_ctrl_c_keeps_rows_and_resume_finishes(root: Path) -> None:
    cli = [sys.executable, "-m", "cdm_console.cli"]
    proc = subprocess.Popen([*cli, *ARGS], env={**os.environ}, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, preexec_fn=_ctrl_c_as_in_a_terminal)
    rows_file = store.study_dir("long") / store.ROWS_FILE
    deadline = time.monotonic() + TIMEOUT_S
    while not rows_file.is_file():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "no row arrived in time"
        time.sleep(0.01)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == 130, err
    kept = store.load_rows("long")
    assert 1 <= len(kept) < 30
    assert f"interrupted: {len(kept)} rows kept" in err and "cdm-console study resume long" in err
    assert "Traceback" not in err

    done = subprocess.run([*cli, "study", "resume", "long", "--workers", "1", "--quiet"], capture_output=True,
                          text=True, timeout=TIMEOUT_S)
    assert done.returncode == 0, done.stderr
    rows = store.load_rows("long")
    assert [r["run"] for r in rows] == list(range(30))
    assert results([r for r in rows if r["run"] in {k["run"] for k in kept}]) == results(kept)


def test_ctrl_c_while_the_cluster_starts_is_held_until_it_is_up() -> None:
    """A LocalCluster interrupted half-built cannot close cleanly: Ctrl-C there is raised once the block is done."""
    from cdm_console.studies.cluster import _ctrl_c_deferred

    reached_end = False
    before = signal.getsignal(signal.SIGINT)
    try:
        with _ctrl_c_deferred():
            signal.pthread_kill(threading.main_thread().ident, signal.SIGINT)  # delivered to this thread now
            reached_end = True
    except KeyboardInterrupt:
        assert reached_end
    else:
        raise AssertionError("the held Ctrl-C was not raised")
    assert signal.getsignal(signal.SIGINT) is before
