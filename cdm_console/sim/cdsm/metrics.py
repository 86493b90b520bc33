"""Metrics of a recorded charging run (the names `cdm-console run --json` prints and the claims ledger reads)."""

from __future__ import annotations

from typing import Any

import numpy as np

from cdm_console.control.cdsm.conditions import (
    Check,
    condition_23,
    condition_24,
    condition_64,
    derivative_bounds,
)
from cdm_console.sim.recorder import Recorder


def _block(rec: Recorder, prefix: str, count: int) -> np.ndarray:
    """(rows, count) of the columns prefix1 .. prefix<count>."""
    return np.column_stack([rec.column(f"{prefix}{i}") for i in range(1, count + 1)])


def charging_metrics(rec: Recorder, line_start_s: float) -> dict[str, Any]:
    """Joint and end-effector path errors, tensions, tension tracking, parameter error and varsigma_hat.

    `joint_err_rise_line_s1` is how far the joint-error norm climbs in the first second of the line
    (Sec. 6.2.3: Theorem 2's error grows at 5-6 s, Theorem 1's does not), above its value when the
    line starts; `joint_err_norm_max_s1` and `_mean_s1` are the largest and the mean error norm in
    the run's first second.
    `varsigma_hat_drift_last_s` is |varsigma_hat(end) - varsigma_hat(end - 1 s)| / varsigma_hat(end).
    """
    if rec.length == 0:
        return {}
    t = rec.column("t")
    joint_err = np.linalg.norm(_block(rec, "reference.q", 3) - _block(rec, "truth.q", 3), axis=1)
    path_err_mm = 1e3 * rec.column("truth.path_error_m")
    tension_err = _block(rec, "command.tension_d", 6) - _block(rec, "truth.tension", 6)
    pi_err = rec.column("truth.param_err_norm")
    varsigma = rec.column("status.varsigma_hat")
    line = (t >= line_start_s) & (t <= line_start_s + 1.0)
    at_line = joint_err[np.searchsorted(t, line_start_s)] if t[-1] >= line_start_s else np.nan
    last_s = np.searchsorted(t, t[-1] - 1.0)
    return {
        "joint_err_norm_mean": float(joint_err.mean()),
        "joint_err_norm_final": float(joint_err[-1]),
        "joint_err_norm_max_s1": float(joint_err[t <= 1.0].max()),
        "joint_err_norm_mean_s1": float(joint_err[t <= 1.0].mean()),
        "joint_err_rise_line_s1": _number(joint_err[line].max() - at_line if line.any() else np.nan),
        "ee_path_err_mean_mm": float(path_err_mm.mean()),
        "ee_path_err_max_mm": float(path_err_mm.max()),
        "min_tension_n": float(rec.column("truth.segment_tension_min").min()),
        "max_tension_n": float(rec.column("truth.segment_tension_max").max()),
        "mean_tension_n": float(_block(rec, "truth.tension", 6).mean()),
        "tension_track_err_rms_n": float(np.sqrt(np.mean(tension_err**2))),
        "param_err_norm_initial": _number(pi_err[0]),
        "param_err_norm_max": _number(np.max(pi_err)),
        "param_err_norm_final": _number(pi_err[-1]),
        "varsigma_hat_final": _number(varsigma[-1]),
        "varsigma_hat_drift_last_s": _number(abs(varsigma[-1] - varsigma[last_s]) / abs(varsigma[-1])),
    }


def _number(value: float) -> float | None:
    """A float, or None where the run has no such quantity (PID has no pi_hat, Theorem 1 no varsigma_hat)."""
    return None if not np.isfinite(value) else float(value)


def gain_conditions(sim: Any) -> list[dict[str, Any]]:
    """Conditions (23), (24) and (64) for the gains of `sim`, with the bounds its record measured."""
    p, rec = sim.params, sim.recorder
    checks: list[Check] = []
    feasible = rec.column("status.feasible") > 0.5
    if sim.controller_name == "theorem1" and feasible.any():
        # eta of (31) assumes J_hat tau0 = mu; ticks where the bounds made that impossible are left out
        checks.append(condition_23(p["rho"], float(rec.column("truth.eta_norm")[feasible].max()),
                                   int((~feasible).sum())))
    if sim.controller_name != "pid":
        kd = np.array([p["KD_1"], p["KD_2"], p["KD_3"]])
        checks += condition_24(p["Lambda"], kd, p["joint_friction"])
    nd_inf, nd_dot_inf = derivative_bounds(_block(rec, "truth.friction_err", 6), sim.control_dt)
    checks += condition_64(p["Lambda1"], p["K_s"], p["K_r"], 6, nd_inf, nd_dot_inf)
    return [{"name": c.name, "holds": c.holds, "detail": c.detail} for c in checks]
