"""The calibration store: atomic saves, listing, activation history, rollback, `latest`, refusals."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cdm_console.calibration import store
from cdm_console.calibration.fkin_fit import CalibrationError

ROBOT = "lims_elbow"


def save(name: str, offset: float = 0.0) -> store.Calibration:
    grid = np.radians(np.linspace(-40.0, 80.0, 241))
    summary = {"procedure": name, "parent": None, "offset_rad": offset, "offset_mm": offset * 17.0}
    return store.save(ROBOT, summary, {"table.theta_rad": grid, "table.fbar_rad": 14.6 * np.sin(grid / 2.0)})


def test_root_follows_the_environment(root: Path) -> None:
    saved = save("fkin")
    assert saved.path.parent == root / "calibrations" / ROBOT
    assert (saved.path / "calibration.yaml").is_file() and (saved.path / "data.npz").is_file()


def test_save_activates_and_rollback_returns_to_the_previous(root: Path) -> None:
    first, second = save("fkin"), save("zero-offset", 1e-3)
    assert first.id != second.id
    assert store.active_id(ROBOT) == second.id
    assert store.resolve(ROBOT, "latest").id == second.id
    assert store.rollback(ROBOT) == first.id
    assert store.resolve(ROBOT, "latest").id == first.id
    with pytest.raises(CalibrationError, match="nothing to roll back"):
        store.rollback(ROBOT)
    store.set_active(ROBOT, second.id)
    assert [c.id for c in store.list_calibrations(ROBOT)] == [first.id, second.id]


def test_a_crash_while_saving_leaves_nothing_half_written(root: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    good = save("fkin")

    def crash(*args: object, **kwargs: object) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(np, "savez_compressed", crash)
    with pytest.raises(OSError, match="disk full"):
        save("zero-offset")
    base = root / "calibrations" / ROBOT
    assert sorted(p.name for p in base.iterdir()) == sorted([good.id, "active.yaml"])
    assert store.active_id(ROBOT) == good.id


def test_a_leftover_staging_folder_is_not_a_calibration(root: Path) -> None:
    good = save("fkin")
    (good.path.parent / ".20991231T000000Z-fkin.abc").mkdir()
    assert [c.id for c in store.list_calibrations(ROBOT)] == [good.id]


def test_refusals_name_the_problem(root: Path) -> None:
    with pytest.raises(CalibrationError, match="no calibration saved"):
        store.resolve(ROBOT, "latest")
    save("fkin")
    with pytest.raises(CalibrationError, match="no calibration 'nope'"):
        store.resolve(ROBOT, "nope")
    with pytest.raises(CalibrationError, match="invalid calibration id"):
        store.load(ROBOT, "../escape")


def test_a_save_killed_before_activation_is_reported(root: Path, monkeypatch: pytest.MonkeyPatch,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    first = save("fkin")
    with monkeypatch.context() as patch:
        patch.setattr(store, "set_active", lambda *a, **k: None)  # the kill: renamed, never activated
        second = save("zero-offset", 1e-3)
    assert store.active_id(ROBOT) == first.id and store.never_activated(ROBOT) == [second.id]
    from cdm_console.cli import main

    assert main(["calibrate", "list", "--robot", ROBOT]) == 0
    out = capsys.readouterr().out
    assert f"{second.id} was saved but never activated" in out and "(saved, never activated)" in out
    store.set_active(ROBOT, second.id)
    assert store.never_activated(ROBOT) == []
