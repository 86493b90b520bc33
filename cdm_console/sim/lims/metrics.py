"""Metrics of a LIMS elbow run, as the paper reports them (Sec. IV)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from cdm_console.sim.loads import Stick
from cdm_console.sim.recorder import Recorder


def lims_metrics(recorder: Recorder, slack_limit_n: float, dt: float, stick: Stick | None) -> dict[str, Any]:
    """MAE and max |θ̃| (deg), range of τ̂ (N·m), time beyond τ_m and below F_0 (s), min tension (N).

    τ̂ is computed as in the paper from the tension sensors, τ̂ = -(dl̄/dθ)(F1 - F2).
    """
    if recorder.length == 0:
        return {}
    err = np.degrees(recorder.column("measurement.theta") - recorder.column("reference.theta_d"))
    tau_hat = recorder.column("measurement.tau_hat")
    tau_m = recorder.column("command.tau_m")
    tensions = np.minimum(recorder.column("measurement.f1"), recorder.column("measurement.f2"))
    excess = np.abs(tau_hat) - tau_m
    result: dict[str, Any] = {
        "mae_deg": float(np.mean(np.abs(err))),
        "max_abs_err_deg": float(np.max(np.abs(err))),
        "tau_hat_min_nm": float(np.min(tau_hat)),
        "tau_hat_max_nm": float(np.max(tau_hat)),
        "tau_exceed_s": float(np.count_nonzero(excess > 0.0) * dt),
        "tau_exceed_max_nm": float(max(0.0, np.max(excess))),
        "min_tension_n": float(np.min(tensions)),
        "below_f0_s": float(np.count_nonzero(tensions < slack_limit_n) * dt),
        "q_tilde_max_deg": float(math.degrees(np.max(np.abs(recorder.column("measurement.q_tilde"))))),
        "theta_range_deg": [
            float(np.degrees(np.min(recorder.column("measurement.theta")))),
            float(np.degrees(np.max(recorder.column("measurement.theta")))),
        ],
    }
    if stick is not None:
        result["stick_peak_force_n"] = float(stick.peak_force_n)
        result["stick_broken"] = bool(stick.broken)
    return result


def mae_between(recorder: Recorder, t_from: float, t_to: float) -> float:
    """MAE of θ̃ (deg) over a time window (e.g. Table II's 1.8-6 s column)."""
    t = recorder.column("t")
    mask = (t >= t_from) & (t <= t_to)
    err = recorder.column("measurement.theta")[mask] - recorder.column("reference.theta_d")[mask]
    return float(np.degrees(np.mean(np.abs(err)))) if err.size else math.nan
