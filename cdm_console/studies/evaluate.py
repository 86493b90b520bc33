"""One study run as a pure function: (robot file contents, experiment, controller, calibration, values) -> row.

This is the single place a study touches a kit, so that the engine does not care which robot
(shipped or plug-in) it runs, or which worker runs it. The metrics are the claims ledger's own
(`claims.runs.finished_metrics`), so a study can rank by or constrain any metric a claim reads. A
worker keeps each kit it built, keyed by the robot file's contents, and refuses a run whose robot
file differs from the one the study was planned with (so rows cannot depend on the worker). A run
that diverges or raises comes back as a row with its status and reason; it never raises.
"""

from __future__ import annotations

import hashlib
import io
import os
import socket
import tempfile
import time
import zipfile
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from cdm_console.claims.runs import finished_metrics
from cdm_console.registry import get_kit

#: Row statuses: finished, stopped by the simulation's own divergence check, refused parameters, raised.
STATUSES = ("ok", "diverged", "invalid", "error")


@dataclass(frozen=True)
class RunBase:
    """What every run of one study shares (sent once per batch of runs)."""

    robot: str
    experiment: str
    controller: str
    calibration: str = "none"
    robot_digest: str = ""
    """sha256 of the robot file the study was planned with ('' for a kit without one)."""
    record: bool = False
    """Also record each run's session and return it (zipped) in the row's `session`."""


def robot_digest(robot: str) -> str:
    """sha256 of the robot's robot file as this machine has it ('' for a kit without one)."""
    path = getattr(get_kit(robot), "robot_file", None)
    return hashlib.sha256(Path(path).read_bytes()).hexdigest() if path and Path(path).is_file() else ""


class RobotFileMismatch(RuntimeError):
    """This worker's robot file is not the one the study was planned with."""


@lru_cache(maxsize=8)
def _kit(robot: str, digest: str) -> Any:
    """The kit of `robot`, once per worker and robot-file contents (its models are built once and kept)."""
    found = robot_digest(robot)
    if digest and found != digest:
        raise RobotFileMismatch(f"{robot}: this worker's robot file (sha256 {found[:12]}) is not the study's "
                                f"({digest[:12]}); install the same robot file on every worker")
    return get_kit(robot)


def evaluate_batch(base: RunBase, points: list[tuple[int, dict[str, Any]]]) -> list[tuple[int, dict[str, Any]]]:
    """Run several points in one task (so scheduling costs little next to the runs); (run, row) each."""
    return [(run, evaluate(base, values, run)) for run, values in points]


def evaluate(base: RunBase, values: dict[str, Any], run: int = 0) -> dict[str, Any]:
    """Run one point to its end and return its row (status, reason, params, metrics, conditions, wall and CPU time)."""
    from cdm_console.params import ParamError

    start, cpu = time.perf_counter(), time.process_time()
    row: dict[str, Any] = {"status": "ok", "reason": "", "params": {}, "metrics": {}, "conditions": {}}
    try:
        kit = _kit(base.robot, base.robot_digest)
        sim = kit.build(base.experiment, base.controller, overrides=values, calibration=base.calibration)
    except (ParamError, ValueError) as exc:
        row["status"], row["reason"] = "invalid", _one_line(exc)
    except RobotFileMismatch as exc:
        row["status"], row["reason"] = "error", _one_line(exc)
    else:
        try:
            metrics, row["session"] = _recorded(sim, run) if base.record else (finished_metrics(sim), None)
            row["params"] = sim.params.as_dict()
            row["metrics"] = {k: v for k, v in metrics.items() if _scalar(v)}
            row["conditions"] = sufficient_conditions(sim)
            if not sim.health.ok:
                row["status"], row["reason"] = "diverged", _one_line(sim.health.reason)
        except Exception as exc:  # a failing run is a row with its reason, never the end of the study
            row["status"], row["reason"] = "error", f"{type(exc).__name__}: {_one_line(exc)}"
    row["wall_s"] = time.perf_counter() - start
    row["cpu_s"] = time.process_time() - cpu
    row["worker"] = worker_name()
    return row


def session_name(run: int) -> str:
    """The recorded session of run `run`, inside the study's `sessions/` folder."""
    return f"run-{run:05d}"


def _recorded(sim: Any, run: int) -> tuple[dict[str, Any], bytes | None]:
    """Run `sim` to its end recording its session; (metrics, the session folder zipped, None if it recorded nothing)."""
    from cdm_console.sessions.writer import SessionWriter

    with tempfile.TemporaryDirectory(prefix="cdm-study-") as tmp:
        writer = SessionWriter.open(sim, session_name(run), root=tmp)
        metrics = finished_metrics(sim, on_tick=writer.update)
        folder = writer.close(complete=True, ended_by="end" if sim.health.ok else "diverged")
        if writer.discarded:
            return metrics, None
        buffer = io.BytesIO()
        with zipfile.ZipFile(buffer, "w", zipfile.ZIP_STORED) as archive:
            for path in sorted(Path(folder).rglob("*")):
                if path.is_file():
                    archive.write(path, path.relative_to(folder).as_posix())
        return metrics, buffer.getvalue()


def sufficient_conditions(sim: Any) -> dict[str, bool]:
    """Whether each paper's sufficient gain conditions hold for this run, one entry per equation number.

    Paper 000: (19)'s k̄ > k (the cable-loop stiffness above the plant's); paper 001: the kit's
    (23), (24), (64) checks; paper 003: (46) and (25). Several checks of one equation are combined.
    """
    meta = sim.metadata()
    params = sim.params
    out: dict[str, bool] = {}
    if "kbar" in params and "k_true" in params:
        out["(19)"] = bool(params["kbar"] > params["k_true"])
    for check in meta.get("gain_conditions") or ():
        key = check["name"].split(" ")[0]
        out[key] = out.get(key, True) and bool(check["holds"])
    if "gains_satisfy_46" in meta:
        out["(46)"] = bool(meta["gains_satisfy_46"])
    if "condition_25" in meta:
        out["(25)"] = bool(meta["condition_25"]["holds"])
    return out


def worker_name() -> str:
    """The Dask worker's name when run on one, else host:pid."""
    try:
        from distributed import get_worker

        return str(get_worker().name)
    except (ImportError, ValueError):
        return f"{socket.gethostname()}:{os.getpid()}"


def _scalar(value: Any) -> bool:
    return isinstance(value, (bool, int, float, str)) or value is None


def _one_line(value: Any) -> str:
    return " ".join(str(value).split())
