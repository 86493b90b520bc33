"""Metrics of a LIMS elbow run, as the paper reports them (Sec. IV)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from cdm_console.sim.loads import Stick
from cdm_console.sim.recorder import Recorder


def lims_metrics(recorder: Recorder, slack_limit_n: float, dt: float, stick: Stick | None,
                 window_s: tuple[float, float] | None = None) -> dict[str, Any]:
    """MAE and max |θ̃| (deg), range of τ̂ (N·m), time beyond τ_m and below F_0 (s), min tension (N).

    τ̂ is computed as in the paper from the tension sensors, τ̂ = -(dl̄/dθ)(F1 - F2). σ counts as
    saturated where |τ_R| > τ_m. The overshoot is the largest θ̃ in the direction of the latest
    change of θ_d (0 for a θ_d that never changes direction of travel past its target). With a
    `window_s` (an experiment's steady part, e.g. Table II's 1.8-6 s) MAE, τ̂ range and min tension
    are also given over that window, with the suffix `_window`.
    """
    if recorder.length == 0:
        return {}
    rows = {name: recorder.column(name) for name in (
        "t", "measurement.theta", "reference.theta_d", "measurement.tau_hat", "command.tau_m", "measurement.f1",
        "measurement.f2", "measurement.q_tilde", "command.tau_r")}
    result = _summary(rows, slack_limit_n, dt)
    if stick is not None:
        result["stick_peak_force_n"] = float(stick.peak_force_n)
        result["stick_broken"] = bool(stick.broken)
    if window_s is not None:
        mask = (rows["t"] >= window_s[0]) & (rows["t"] <= window_s[1])
        if mask.any():
            inside = _summary({k: v[mask] for k, v in rows.items()}, slack_limit_n, dt)
            for key in ("mae_deg", "tau_hat_min_nm", "tau_hat_max_nm", "min_tension_n"):
                result[f"{key}_window"] = inside[key]
    return result


def _summary(rows: dict[str, np.ndarray], slack_limit_n: float, dt: float) -> dict[str, Any]:
    theta, theta_d = rows["measurement.theta"], rows["reference.theta_d"]
    err = np.degrees(theta - theta_d)
    tau_hat, tau_m = rows["measurement.tau_hat"], rows["command.tau_m"]
    tensions = np.minimum(rows["measurement.f1"], rows["measurement.f2"])
    excess = np.abs(tau_hat) - tau_m
    return {
        "mae_deg": float(np.mean(np.abs(err))),
        "max_abs_err_deg": float(np.max(np.abs(err))),
        "overshoot_deg": _overshoot_deg(err, theta_d),
        "tau_hat_min_nm": float(np.min(tau_hat)),
        "tau_hat_max_nm": float(np.max(tau_hat)),
        "tau_hat_span_nm": float(np.max(tau_hat) - np.min(tau_hat)),
        "tau_exceed_s": float(np.count_nonzero(excess > 0.0) * dt),
        "tau_exceed_max_nm": float(max(0.0, np.max(excess))),
        "sigma_saturated_s": float(np.count_nonzero(np.abs(rows["command.tau_r"]) > tau_m) * dt),
        "min_tension_n": float(np.min(tensions)),
        "below_f0_s": float(np.count_nonzero(tensions < slack_limit_n) * dt),
        "q_tilde_max_deg": float(math.degrees(np.max(np.abs(rows["measurement.q_tilde"])))),
        "theta_min_deg": float(np.degrees(np.min(theta))),
        "theta_max_deg": float(np.degrees(np.max(theta))),
    }


def _overshoot_deg(err_deg: np.ndarray, theta_d: np.ndarray) -> float:
    """Largest θ̃ (deg) past the target in the direction θ_d last moved; 0 if θ_d never moves."""
    change = np.sign(np.diff(theta_d, prepend=theta_d[0]))
    moving = np.flatnonzero(change)
    if moving.size == 0:
        return 0.0
    direction = change[moving[np.maximum(np.searchsorted(moving, np.arange(change.size), side="right") - 1, 0)]]
    direction[: moving[0]] = 0.0
    return float(max(0.0, np.max(direction * err_deg)))
