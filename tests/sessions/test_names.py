"""Session names cannot escape the sessions root or collide with other stored data."""

from __future__ import annotations

from pathlib import Path

import pytest

from cdm_console.sessions.store import SessionError, session_dir, session_names, sessions_root, validate_name
from cdm_console.sessions.units import column_unit


@pytest.mark.parametrize(
    "name", ["../evil", "a/b", "/abs", "..", ".hidden", "", "a" * 65, "x\\y", "sp ace", "calibrations", "a..b",
             "calibrations\n", "ok\n", "ok\r", "ok\x00"]
)
def test_bad_names_are_refused(name: str) -> None:
    with pytest.raises(SessionError, match="invalid session name"):
        validate_name(name)


@pytest.mark.parametrize("name", ["exp1", "Exp1_load-0.7kg", "2026-12-14.run3"])
def test_good_names_stay_inside_the_root(name: str, tmp_path: Path) -> None:
    path = session_dir(name, tmp_path)
    assert path.parent == tmp_path and path.name == name


def test_root_comes_from_the_environment(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("CDM_CONSOLE_SESSIONS", str(tmp_path))
    assert sessions_root() == tmp_path
    monkeypatch.delenv("CDM_CONSOLE_SESSIONS")
    assert sessions_root().name == "sessions"


def test_listing_skips_calibrations_and_stray_folders(recorded, root: Path) -> None:
    recorded("b", duration_s=0.05)
    recorded("a", duration_s=0.05)
    (root / "calibrations" / "lims_elbow").mkdir(parents=True)
    (root / "stray").mkdir()
    assert session_names(root) == ["a", "b"]


def test_units_come_from_the_declaration_then_the_name() -> None:
    assert column_unit("measurement.theta", {"measurement.theta": "rad"}) == "rad"
    assert column_unit("command.dq_rad_s") == "rad/s" and column_unit("truth.tau_nm") == "N·m"
    assert column_unit("t") == "s" and column_unit("status.ok") == "-"
