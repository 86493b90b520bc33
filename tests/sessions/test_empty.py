"""A session with no rows is never kept as a record, and every reader of a stored one refuses it in one line."""

from __future__ import annotations

from pathlib import Path

import pytest

from cdm_console.cli import main
from cdm_console.sessions.compare import compare
from cdm_console.sessions.exporters import export
from cdm_console.sessions.replay import Replay
from cdm_console.sessions.report import write_report
from cdm_console.sessions.session import load_session
from cdm_console.sessions.store import SessionError
from cdm_console.sessions.writer import SessionWriter

from .fake_sim import FakeSim


def test_a_recording_that_took_no_row_is_discarded(root: Path) -> None:
    writer = SessionWriter.open(FakeSim(0.1), "idle", root=root)
    writer.close()
    assert writer.discarded and not (root / "idle").exists()


def killed_before_first_chunk(root: Path) -> str:
    """A session folder as a kill leaves it before anything was flushed: metadata, no rows."""
    SessionWriter.open(FakeSim(0.1), "empty", root=root)  # never closed
    return "empty"


@pytest.mark.parametrize("fmt", ["csv", "mcap"])
def test_export_of_an_empty_session_is_refused(root: Path, tmp_path: Path, fmt: str) -> None:
    session = load_session(killed_before_first_chunk(root), root)
    with pytest.raises(SessionError, match="'empty' holds no recorded rows; nothing to export"):
        export(session, fmt, tmp_path / f"out.{fmt}")


def test_replay_compare_report_of_an_empty_session_are_refused(recorded, root: Path, tmp_path: Path) -> None:
    recorded("full", duration_s=0.05)
    empty, full = load_session(killed_before_first_chunk(root), root), load_session("full", root)
    with pytest.raises(SessionError, match="nothing to replay"):
        Replay(empty)
    with pytest.raises(SessionError, match="nothing to compare"):
        compare(full, empty)
    with pytest.raises(SessionError, match="nothing to report"):
        write_report([full, empty], tmp_path / "report")


@pytest.mark.parametrize(
    "argv",
    [["sessions", "export", "empty", "--format", "csv", "--out", "OUT/x.csv"],
     ["sessions", "export", "empty", "--format", "mcap", "--out", "OUT/x.mcap"],
     ["sessions", "compare", "empty", "empty"], ["sessions", "report", "empty", "--out", "OUT/r"]],
    ids=["csv", "mcap", "compare", "report"],
)
def test_cli_gives_one_line(root: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str]) -> None:
    killed_before_first_chunk(root)
    assert main([a.replace("OUT", str(tmp_path)) for a in argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "holds no recorded rows" in err[0], err


def test_run_save_with_an_empty_name_is_refused(root: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", "--robot", "zylon_6dof", "--set", "steps=2", "--set", "hold_s=0.1", "--set",
                 "last_interval_s=0.1", "--save", ""]) == 2
    assert "invalid session name ''" in capsys.readouterr().err
