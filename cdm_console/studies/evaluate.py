"""One study run as a pure function: (robot, experiment, controller, calibration, values) -> row.

This is the single place a study touches a kit, so that the engine does not care which robot
(shipped or plug-in) it runs, or which worker runs it. A run that diverges or raises comes back
as a row with its status and reason; it never raises.
"""

from __future__ import annotations

import os
import socket
import time
from typing import Any

from cdm_console.registry import get_kit
from cdm_console.sim.runner import run_to_end

#: Row statuses: finished, stopped by the simulation's own divergence check, refused parameters, raised.
STATUSES = ("ok", "diverged", "invalid", "error")


def evaluate(robot: str, experiment: str, controller: str, calibration: str, values: dict[str, Any]) -> dict[str, Any]:
    """Run one point to its end and return its row (status, reason, params, metrics, conditions, wall time)."""
    from cdm_console.params import ParamError

    start = time.perf_counter()
    row: dict[str, Any] = {"status": "ok", "reason": "", "params": {}, "metrics": {}, "conditions": {}}
    try:
        sim = get_kit(robot).build(experiment, controller, overrides=values, calibration=calibration)
    except (ParamError, ValueError) as exc:
        return {**row, "status": "invalid", "reason": _one_line(exc), "wall_s": time.perf_counter() - start,
                "worker": worker_name()}
    try:
        run_to_end(sim)
        row["params"] = sim.params.as_dict()
        row["metrics"] = {k: v for k, v in sim.metrics().items() if _scalar(v)}
        row["conditions"] = sufficient_conditions(sim)
        if not sim.health.ok:
            row["status"], row["reason"] = "diverged", _one_line(sim.health.reason)
    except Exception as exc:  # a failing run is a row with its reason, never the end of the study
        row["status"], row["reason"] = "error", f"{type(exc).__name__}: {_one_line(exc)}"
    row["wall_s"] = time.perf_counter() - start
    row["worker"] = worker_name()
    return row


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
