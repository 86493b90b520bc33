"""Saved calibrations: `<sessions root>/calibrations/<robot>/<id>/` with `calibration.yaml` and `data.npz`.

The sessions root is the repository's `sessions/` unless $CDM_CONSOLE_SESSIONS names another.
Each calibration is written whole into a hidden temporary folder and renamed into place, and
the robot's `active.yaml` (the active id and the activation history) is replaced atomically, so
a crash or an abort at any moment leaves either the old state or the new one, never a mixture.

`latest` names the active calibration: the one saved last, unless another was activated or the
operator rolled back since.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import Field

from cdm_console.calibration.fkin_fit import CalibrationError
from cdm_console.calibration.table import CalibratedKinematics
from cdm_console.model.lims.cables import FkinModel
from cdm_console.model.robot_file import load_yaml
from cdm_console.model.robot_schema import Section, validate
from cdm_console.sessions.store import is_safe_name, sessions_root

SUMMARY_FILE = "calibration.yaml"
DATA_FILE = "data.npz"
ACTIVE_FILE = "active.yaml"


class Record(Section):
    """What calibration.yaml holds (read back with the strict YAML rules, then these types; unknown keys refused):
    what `save` adds, then the summary of the procedure that wrote it (`fkin` or `zero-offset`)."""

    id: str
    robot: str
    created_utc: str
    procedure: str
    parent: str | None
    offset_rad: float
    offset_mm: float
    known_load_kg: float | None = None
    procedure_params: dict[str, Any] = Field(default_factory=dict)
    rig_overrides: dict[str, Any] = Field(default_factory=dict)
    dq_tau_range_nm_per_rad: list[float] | None = None
    rounds: list[Any] | None = None
    converged: bool | None = None
    simulation_truth: dict[str, Any] = Field(default_factory=dict)


class ActiveState(Section):
    """active.yaml: the active id and every id activated, in order."""

    active: str | None
    history: list[str]


def robot_dir(robot: str, root: str | Path | None = None) -> Path:
    """Where the robot's calibrations live."""
    if not is_safe_name(robot):
        raise CalibrationError(f"invalid robot name {robot!r}")
    return sessions_root(root) / "calibrations" / robot


def _checked_id(calibration_id: str) -> str:
    if not is_safe_name(calibration_id):
        raise CalibrationError(f"invalid calibration id {calibration_id!r}")
    return calibration_id


@dataclass(frozen=True)
class Calibration:
    """One saved calibration: its summary (the YAML) and, on demand, its arrays."""

    id: str
    robot: str
    path: Path
    summary: dict[str, Any]

    def arrays(self) -> dict[str, np.ndarray]:
        """Every saved array (the table and the raw data behind it)."""
        with np.load(self.path / DATA_FILE) as data:
            return {name: data[name] for name in data.files}

    def kinematics(self, ideal: FkinModel) -> CalibratedKinematics:
        """The calibrated f_kin, for a controller's knowledge."""
        arrays = self.arrays()
        return CalibratedKinematics(arrays["table.theta_rad"], arrays["table.fbar_rad"],
                                    float(self.summary["offset_rad"]), ideal)


def save(robot: str, summary: dict[str, Any], arrays: dict[str, np.ndarray], *,
         root: str | Path | None = None) -> Calibration:
    """Write a new calibration atomically and make it the active one; returns it."""
    base = robot_dir(robot, root)
    base.mkdir(parents=True, exist_ok=True)
    created = datetime.now(UTC)
    calibration_id = _fresh_id(base, created, str(summary.get("procedure", "cal")))
    record = {"id": calibration_id, "robot": robot, "created_utc": created.isoformat(timespec="seconds"), **summary}
    staging = Path(tempfile.mkdtemp(prefix=f".{calibration_id}.", dir=base))
    try:
        staging.chmod(0o755)
        (staging / SUMMARY_FILE).write_text(yaml.safe_dump(record, sort_keys=False), encoding="utf-8")
        np.savez_compressed(staging / DATA_FILE, **arrays)
        os.rename(staging, base / calibration_id)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    set_active(robot, calibration_id, root=root)
    return load(robot, calibration_id, root=root)


def _fresh_id(base: Path, created: datetime, procedure: str) -> str:
    stem = f"{created:%Y%m%dT%H%M%SZ}-{procedure}"
    candidate, n = stem, 1
    while (base / candidate).exists():
        n += 1
        candidate = f"{stem}-{n}"
    return candidate


def load(robot: str, calibration_id: str, *, root: str | Path | None = None) -> Calibration:
    """A saved calibration, or CalibrationError naming what exists."""
    path = robot_dir(robot, root) / _checked_id(calibration_id)
    if not (path / SUMMARY_FILE).is_file():
        known = ", ".join(c.id for c in list_calibrations(robot, root=root)) or "none"
        raise CalibrationError(f"no calibration {calibration_id!r} for {robot}; saved: {known}")
    file = path / SUMMARY_FILE
    summary = validate(load_yaml(file, CalibrationError), Record, file, CalibrationError)
    if (summary["id"], summary["robot"]) != (calibration_id, robot):
        raise CalibrationError(f"{file}: id, robot: expected {calibration_id!r}, {robot!r} (its folder), got "
                               f"{summary['id']!r}, {summary['robot']!r}")
    return Calibration(calibration_id, robot, path, summary)


def list_calibrations(robot: str, *, root: str | Path | None = None) -> list[Calibration]:
    """Every saved calibration of the robot, oldest first (staging folders are not listed)."""
    base = robot_dir(robot, root)
    if not base.is_dir():
        return []
    found = [load(robot, p.name, root=root) for p in base.iterdir()
             if not p.name.startswith(".") and (p / SUMMARY_FILE).is_file()]
    return sorted(found, key=lambda c: (str(c.summary.get("created_utc", "")), c.id))


def _read_active(robot: str, root: str | Path | None) -> dict[str, Any]:
    path = robot_dir(robot, root) / ACTIVE_FILE
    if not path.is_file():
        return {"active": None, "history": []}
    return validate(load_yaml(path, CalibrationError), ActiveState, path, CalibrationError)


def _write_active(robot: str, state: dict[str, Any], root: str | Path | None) -> None:
    base = robot_dir(robot, root)
    fd, tmp = tempfile.mkstemp(prefix=".active.", dir=base)
    with os.fdopen(fd, "w", encoding="utf-8") as handle:
        yaml.safe_dump(state, handle, sort_keys=False)
    os.chmod(tmp, 0o644)
    os.replace(tmp, base / ACTIVE_FILE)


def never_activated(robot: str, *, root: str | Path | None = None) -> list[str]:
    """Saved calibrations that were never made active: `save` was interrupted between its rename and
    the activation (controllers do not use them until `activate`)."""
    history = set(_read_active(robot, root)["history"])
    return [c.id for c in list_calibrations(robot, root=root) if c.id not in history]


def active_id(robot: str, *, root: str | Path | None = None) -> str | None:
    """The id controllers get for `latest`, or None before the first calibration."""
    return _read_active(robot, root)["active"]


def set_active(robot: str, calibration_id: str, *, root: str | Path | None = None) -> None:
    """Make a saved calibration the active one (remembered for rollback)."""
    load(robot, calibration_id, root=root)
    state = _read_active(robot, root)
    state["history"] = [*state["history"], calibration_id]
    state["active"] = calibration_id
    _write_active(robot, state, root)


def rollback(robot: str, *, root: str | Path | None = None) -> str:
    """Re-activate the calibration that was active before the current one; returns its id."""
    state = _read_active(robot, root)
    history = list(state["history"])
    current = state["active"]
    while history and history[-1] == current:
        history.pop()
    if not history:
        raise CalibrationError(f"nothing to roll back to: {current or 'no calibration'} is the only one activated")
    state["active"], state["history"] = history[-1], history
    _write_active(robot, state, root)
    return history[-1]


def resolve(robot: str, spec: str, *, root: str | Path | None = None) -> Calibration:
    """`latest` (the active calibration) or an id, as a loaded calibration."""
    if spec == "latest":
        current = active_id(robot, root=root)
        if current is None:
            raise CalibrationError(f"no calibration saved for {robot}; run `cdm-console calibrate --robot {robot} "
                                   "--procedure fkin` first")
        spec = current
    return load(robot, spec, root=root)
