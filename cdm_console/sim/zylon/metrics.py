"""Metrics of a random-steps run, from the recorded columns (names as in the CLI's --json output).

- final_err_max_rad: the largest |q_e| over joints at the end of any interval.
- settling_time_max_s: the longest time, over steps and joints, from the step until q stays
  within max(fraction·|step|, floor) of its target q*; a joint still outside at the end of the
  interval counts the whole interval (it did not settle).
- overshoot_max_rad: the largest excursion of q beyond q* in the direction of the step (≥ 0).
- v_increase_max: the largest V_{k+1} − V_k between consecutive samples of one V segment (an
  interval, or its part after a live gain change), divided by V at the segment's start
  (negative: V decreased everywhere). Segments that start at V = 0 (the initial hold, which
  starts at its equilibrium) are left out.
"""

from __future__ import annotations

from typing import Any

import numpy as np


def _settling_time(t: np.ndarray, q: np.ndarray, target: np.ndarray, band: np.ndarray, t_start: float) -> float:
    """Time from t_start until every joint stays within `band` of `target` (the interval if never)."""
    outside = np.abs(q - target) > band
    worst = 0.0
    for j in range(q.shape[1]):
        hits = np.flatnonzero(outside[:, j])
        if hits.size:
            worst = max(worst, float(t[min(hits[-1] + 1, len(t) - 1)] - t_start))
    return worst


def step_metrics(
    rec: dict[str, np.ndarray],
    n: int,
    v_start: list[float],
    *,
    settling_fraction: float,
    settling_floor_rad: float,
    gains_satisfy_46: bool,
) -> dict[str, Any]:
    """The five metrics of a random-steps run from the recorded columns; `v_start` is V at each segment's start."""
    t = rec["t"]
    interval = rec["status.interval"].astype(int)
    q = np.column_stack([rec[f"measurement.q_{j + 1}"] for j in range(n)])
    q_star = np.column_stack([rec[f"reference.q_star_{j + 1}"] for j in range(n)])
    v = rec["status.V"]
    final_err = settling = overshoot = 0.0
    v_increase = -np.inf
    previous_target = None
    for k in range(int(interval.max()) + 1 if len(t) else 0):
        rows = np.flatnonzero(interval == k)
        if rows.size == 0:
            continue
        target = q_star[rows[0]]
        final_err = max(final_err, float(np.max(np.abs(target - q[rows[-1]]))))
        if previous_target is not None:
            step = target - previous_target
            t0 = float(t[rows[0]] - (t[1] - t[0]))
            band = np.maximum(settling_fraction * np.abs(step), settling_floor_rad)
            settling = max(settling, _settling_time(t[rows], q[rows], target, band, t0))
            excursion = np.sign(step) * (q[rows] - target)
            overshoot = max(overshoot, float(np.max(excursion, initial=0.0)))
        previous_target = target
    segment = rec["status.v_segment"].astype(int)
    for s, start in enumerate(v_start):
        rows = np.flatnonzero(segment == s)
        if start > 0 and rows.size:
            series = np.concatenate(([start], v[rows]))
            v_increase = max(v_increase, float(np.max(np.diff(series)) / start))
    return {
        "final_err_max_rad": final_err,
        "settling_time_max_s": settling,
        "overshoot_max_rad": overshoot,
        "v_increase_max": float(v_increase) if np.isfinite(v_increase) else 0.0,
        "gains_satisfy_46": bool(gains_satisfy_46),
    }
