"""Overwriting a session (`--force`) replaces it only once the new recording holds rows; a kill in between
leaves the old one, put back at the next start when the kill caught the swap itself."""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from pathlib import Path

from cdm_console.sessions.leftovers import MIN_AGE_S, clean_leftovers
from cdm_console.sessions.session import load_session
from cdm_console.sessions.store import session_names
from cdm_console.sessions.writer import SessionWriter

from .fake_sim import FakeSim


def _hidden(root: Path) -> list[str]:
    return sorted(p.name for p in root.iterdir() if p.name.startswith("."))


def test_an_overwrite_that_recorded_nothing_keeps_the_old_session(recorded: Callable[..., FakeSim],
                                                                  root: Path) -> None:
    recorded("run1", duration_s=0.05)
    before = load_session("run1", root).meta["created_utc"]
    writer = SessionWriter.open(FakeSim(0.1), "run1", root=root, force=True)
    assert session_names(root) == ["run1"]  # the staging folder is not a session
    writer.close()
    assert writer.discarded
    assert load_session("run1", root).meta["created_utc"] == before
    assert len(load_session("run1", root).t) > 0
    assert _hidden(root) == []


def test_an_overwrite_with_rows_replaces_the_old_session(recorded: Callable[..., FakeSim], root: Path) -> None:
    recorded("run1", duration_s=0.05)
    recorded_again = FakeSim(0.2)
    writer = SessionWriter.open(recorded_again, "run1", root=root, force=True)
    for _ in range(200):
        recorded_again.step()
        writer.update()
    assert writer.close() == root / "run1" and not writer.discarded
    session = load_session("run1", root)
    assert session.meta["name"] == "run1" and session.meta["complete"]
    assert len(session.t) == 200
    assert _hidden(root) == [] and session_names(root) == ["run1"]


def test_a_kill_during_the_swap_puts_the_old_session_back(recorded: Callable[..., FakeSim], root: Path) -> None:
    recorded("run1", duration_s=0.05)
    staged = SessionWriter.open(FakeSim(0.1), "run1", root=root, force=True)._dir  # killed before its first rows
    os.rename(root / "run1", root / ".run1.old-x1y2")  # killed between the swap's two renames
    old = time.time() - MIN_AGE_S - 1
    for path in (staged, root / ".run1.old-x1y2"):
        os.utime(path, (old, old))
    note = clean_leftovers(root)
    assert "put back 1 session(s)" in note and "1 unfinished folder(s)" in note
    assert session_names(root) == ["run1"] and _hidden(root) == []
    assert len(load_session("run1", root).t) > 0


def test_a_staged_overwrite_waiting_for_its_first_rows_is_not_a_leftover(recorded: Callable[..., FakeSim],
                                                                       root: Path) -> None:
    """A console may hold a paused recording for minutes before its first rows; another command's start-up
    cleaning must not take its staging folder meanwhile."""
    recorded("run1", duration_s=0.05)
    sim = FakeSim(0.1)
    writer = SessionWriter.open(sim, "run1", root=root, force=True, flush_interval_s=0.0)
    old = time.time() - MIN_AGE_S - 1
    os.utime(writer._dir, (old, old))
    writer.update()  # paused: no rows, but the writer is alive
    assert clean_leftovers(root) == ""
    for _ in range(50):
        sim.step()
        writer.update()
    writer.close()
    assert len(load_session("run1", root).t) == 50 and _hidden(root) == []
