"""What a kill leaves under the sessions root is removed at the next start, with one line saying so."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest

from cdm_console.cli import main
from cdm_console.sessions.leftovers import MIN_AGE_S, clean_leftovers, leftovers


def _aged(path: Path) -> Path:
    old = time.time() - MIN_AGE_S - 1
    os.utime(path, (old, old))
    return path


def _killed_layout(root: Path) -> list[Path]:
    """The temporaries of a recorder and a calibration save killed mid-write, plus what must stay."""
    chunks = root / "run1" / "chunks"
    chunks.mkdir(parents=True)
    (chunks / "000000.npz").write_bytes(b"kept")
    (root / "run1" / "session.yaml").write_text("name: run1\n")
    cal = root / "calibrations" / "lims_elbow"
    (cal / "20261215T000000Z-fkin").mkdir(parents=True)
    (cal / "active.yaml").write_text("active: null\nhistory: []\n")
    staging = cal / ".20261215T000001Z-fkin.x1y2"
    staging.mkdir()
    (staging / "calibration.yaml").write_text("half")
    junk = [chunks / "000001.npz.tmp", root / "run1" / "session.yaml.tmp", cal / ".active.abc123", staging]
    for path in junk[:3]:
        path.write_bytes(b"")
    return [_aged(p) for p in junk]


def test_leftovers_are_found_and_only_they_are_removed(root: Path) -> None:
    junk = _killed_layout(root)
    fresh = root / "run1" / "chunks" / "000002.npz.tmp"
    fresh.write_bytes(b"")  # being written right now by another process: left alone
    assert sorted(leftovers(root)) == sorted(junk)
    note = clean_leftovers(root)
    assert note.startswith("cleaned up after an interrupted run: removed 3 unfinished file(s) and 1 unfinished "
                           "folder(s)")
    assert not any(p.exists() for p in junk) and fresh.exists()
    assert (root / "run1" / "chunks" / "000000.npz").read_bytes() == b"kept"
    assert (root / "calibrations" / "lims_elbow" / "20261215T000000Z-fkin").is_dir()
    assert clean_leftovers(root) == ""


def test_the_next_start_says_so_in_one_line(root: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _killed_layout(root)
    assert main(["sessions", "list"]) == 0
    err = [line for line in capsys.readouterr().err.strip().splitlines() if "is unreadable" not in line]
    assert len(err) == 1 and "cleaned up after an interrupted run" in err[0]  # (the layout's run1 is a stub)
    main(["sessions", "list"])
    assert "cleaned up" not in capsys.readouterr().err
