"""The compiled CDSM charging tick (numba): many control ticks of `CdsmSimulation.step` in one call.

Per tick, exactly as the Python tick: the quantised sensors, the built-in controllers on measurements and
nominal knowledge only (control/cdsm/compiled.py), the plant's steps (plant_kernel.advance), the truth
routing at the new state, one recorded row, and the divergence check. Every value on the closed loop is
computed bit for bit as in Python; the recorded-only columns (tip, path distance, norms) too, with the
same library calls. Arguments are plain arrays and numbers (packed by compiled_run.py).
"""

from __future__ import annotations

import math

import numpy as np

from cdm_console.control.cdsm.compiled import H_PI, H_SIGMA, H_VS, L_KIND, PID, THEOREM2, controller_tick
from cdm_console.control.cdsm.numpy_blas import dot, matvec
from cdm_console.jit import njit
from cdm_console.model.cdsm.routing_kernel import evaluate_routing
from cdm_console.sim.cdsm.plant_kernel import advance

# rig array: the run's constants for one call
(R_DT, R_PLANT_STEPS, R_PLANT_DT, R_JOINT_QUANTUM, R_MOTOR_QUANTUM, R_TENSION_QUANTUM, R_LEAD, R_SLIDER_MASS,
 R_SLIDER_DAMPING, R_T_MIN, R_T_MAX, R_RUNAWAY, R_STIFFNESS, R_CABLE_DAMPING, R_FRICTION, R_GRAVITY, R_NOMINAL_MU,
 R_NOMINAL_V_SAT, R_PAID_OUT, R_TRUE_MU, R_TRUE_V_SAT, R_NOMINAL_LEAD, R_NOMINAL_MASS, R_NOMINAL_DAMPING) = range(24)
RIG_SIZE = 24
"""R_LEAD, R_SLIDER_MASS and R_SLIDER_DAMPING are the plant's and its sensors' (truth); the R_NOMINAL_ ones
are what the tension controller knows of the actuator."""
# path array (ChargingPath.distance_m)
P_CENTRE_X, P_CENTRE_Y, P_RADIUS, P_ANGLE, P_PHI1, P_LINE, P_P0X, P_P0Y, P_P1X, P_P1Y, P_DIRX, P_DIRY = range(12)
PATH_SIZE = 12
OK, DIVERGED, PYTHON = 0, 1, 2
"""run_ticks' status: all ticks done, stopped by the divergence check, or stopped before a tick only Python can do."""


@njit(cache=True)
def _distance(fns, path, x, y):  # pragma: no cover - compiled
    """`ChargingPath.distance_m` of the point (x, y)."""
    rel_x, rel_y = x - path[P_CENTRE_X], y - path[P_CENTRE_Y]
    gamma0 = path[P_PHI1] - path[P_ANGLE]
    angle = math.atan2(rel_x, -rel_y) - gamma0
    angle = (angle + math.pi) % (2 * math.pi) - math.pi
    if 0.0 <= angle <= path[P_ANGLE]:
        arc = abs(math.hypot(rel_x, rel_y) - path[P_RADIUS])
    else:
        arc = min(math.hypot(x - path[P_P0X], y - path[P_P0Y]), math.hypot(x - path[P_P1X], y - path[P_P1Y]))
    offset = np.array([x - path[P_P1X], y - path[P_P1Y]])
    along = min(max(dot(fns, offset, path[P_DIRX : P_DIRY + 1].copy()), 0.0), path[P_LINE])
    line = math.hypot(offset[0] - along * path[P_DIRX], offset[1] - along * path[P_DIRY])
    return min(arc, line)


@njit(cache=True)
def _quantised(value, quantum):  # pragma: no cover - compiled
    return np.rint(value / quantum) * quantum


@njit(cache=True, aot=("Tuple((i8, f8, i8))("
                       "i8, f8, i8[:], i8, f8[:], f8[:], f8[:], f8[:], f8[:], f8[:], f8[:], f8[:], f8[:,:], "
                       "i8[:], i8[:,:], i8[:], i8[:,:], f8[:,:,:], f8[:,:], i8[:,:], f8[:,:,:], f8[:,:], f8[:], "
                       "f8[:], f8[:], f8[:], f8[:], f8[:], f8[:], f8[:], f8[:], f8[:], f8[:], f8[:,:], f8[:,:], "
                       "f8[:,:], f8[:,:], f8[:,:], i8)",))
def run_ticks(n, t, fns, lwork, rig, path, lengths, law, high, pi_low, pi_high, low, low_state, istate, sets, sizes,
              nominal_bodies, nominal_local, nominal_entry, true_bodies, true_local, true_entry, rigid_body, pi_true,
              q, v, x, xd, tension, free_length, external_torque, q_prev, x_prev, ref_q, ref_qd, ref_qdd, ref_tips,
              data, row):  # pragma: no cover - compiled
    """Up to n control ticks from time t, state arrays updated in place, one row each into data[row:].

    Returns (ticks done, t, status): status OK, DIVERGED (the last tick recorded failed the check) or PYTHON
    (the next tick needs the Python tick; nothing of it was done).
    """
    dt = rig[R_DT]
    lead = rig[R_LEAD]
    last_ref = ref_q.shape[0] - 1
    mu, tensions_d, slider_acc_ff, torque = np.empty(3), np.empty(6), np.empty(6), np.empty(6)
    q_m, x_m, tension_m = np.empty(3), np.empty(6), np.empty(6)
    truth = evaluate_routing(q, v, lengths, true_bodies, true_local, true_entry, rig[R_TRUE_MU], rig[R_TRUE_V_SAT],
                             False)
    for done in range(n):
        for j in range(3):
            q_m[j] = _quantised(q[j], rig[R_JOINT_QUANTUM])
        qd_m = (q_m - q_prev) / dt
        for i in range(6):
            x_m[i] = np.rint(x[i] / lead / rig[R_MOTOR_QUANTUM]) * rig[R_MOTOR_QUANTUM] * lead
            tension_m[i] = _quantised(tension[i], rig[R_TENSION_QUANTUM])
        xd_m = (x_m - x_prev) / dt
        tick = min(int(np.rint(t / dt)), last_ref)
        feasible, ok = controller_tick(
            fns, lwork, law, lengths, high, pi_low, pi_high, low, low_state, istate, sets, sizes, nominal_bodies,
            nominal_local, nominal_entry, rig[R_NOMINAL_MU], rig[R_NOMINAL_V_SAT], rig[R_PAID_OUT] != 0.0,
            rig[R_T_MIN], rig[R_T_MAX], rig[R_NOMINAL_LEAD], rig[R_NOMINAL_MASS], rig[R_NOMINAL_DAMPING], q_m, qd_m,
            xd_m, tension_m, ref_q[tick], ref_qd[tick], ref_qdd[tick], dt, mu, tensions_d, slider_acc_ff, torque)
        if not ok:
            return done, t, PYTHON
        q_prev[:] = q_m
        x_prev[:] = x_m
        truth_j = truth[8]
        xd_before = xd.copy()
        tension[:] = advance(q, v, x, xd, int(rig[R_PLANT_STEPS]), rig[R_PLANT_DT], torque / lead, external_torque,
                             rig[R_FRICTION], lengths, true_bodies, true_local, true_entry, rig[R_TRUE_MU],
                             rig[R_TRUE_V_SAT], free_length, rig[R_STIFFNESS], rig[R_CABLE_DAMPING], rig[R_GRAVITY],
                             rigid_body, rig[R_SLIDER_MASS], rig[R_SLIDER_DAMPING])
        truth = evaluate_routing(q, v, lengths, true_bodies, true_local, true_entry, rig[R_TRUE_MU],
                                 rig[R_TRUE_V_SAT], False)
        t += dt
        _record(fns, data[row + done], t, dt, rig, path, lengths, law, high, pi_true, ref_q, ref_tips, q, xd, tension,
                truth[4], xd_before, xd_m, slider_acc_ff, q_m, mu, tensions_d, tension_m, torque, truth_j, feasible,
                last_ref)
        if _diverged(q, v, tension, rig[R_RUNAWAY] * rig[R_T_MAX]):
            return done + 1, t, DIVERGED
    return n, t, OK


@njit(cache=True)
def _diverged(q, v, tension, limit):  # pragma: no cover - compiled
    """`CdsmSimulation._check_health`'s test (the reason is worded in Python from the same state)."""
    speed = np.abs(v).max()
    if not (np.isfinite(q).all() and np.isfinite(speed) and np.isfinite(tension).all()):
        return True
    return speed >= 100.0 or tension.max() > limit


@njit(cache=True)
def _record(fns, out, t, dt, rig, path, lengths, law, high, pi_true, ref_q, ref_tips, q, xd, tension, ratios,
            xd_before, xd_m, slider_acc_ff, q_m, mu, tensions_d, tension_m, torque, truth_j, feasible,
            last_ref):  # pragma: no cover - compiled
    """One row of COLUMNS (simulation.py) in `out`."""
    tick = min(int(np.rint(t / dt)), last_ref)
    out[0] = t
    out[1:4] = ref_q[tick]
    out[4:7] = q_m
    out[7:10] = q
    out[10:13] = mu
    out[13:19] = tensions_d
    out[19:25] = tension_m
    out[25:31] = tension
    out[31:37] = torque
    for i in range(6):
        out[37 + i] = (rig[R_SLIDER_MASS] * ((xd[i] - xd_before[i]) / dt - slider_acc_ff[i])
                       + rig[R_SLIDER_DAMPING] * (xd_before[i] - xd_m[i]))
    out[43], out[44] = ref_tips[tick, 0], ref_tips[tick, 1]
    tip_x = tip_y = s = 0.0
    for k in range(3):
        s += q[k]
        tip_x += lengths[k] * math.cos(s)
        tip_y += lengths[k] * math.sin(s)
    out[45], out[46], out[47] = tip_x, tip_y, q[0] + q[1] + q[2]
    out[48] = _distance(fns, path, tip_x, tip_y)
    low, high_t = tension.min(), tension.max()
    seg_low, seg_high = np.inf, -np.inf
    for k in range(ratios.shape[0]):
        segment = tension[k // 5] * ratios[k]
        seg_low, seg_high = min(seg_low, segment), max(seg_high, segment)
    out[49], out[50] = min(seg_low, low), max(seg_high, high_t)
    adaptive = law[L_KIND] != PID
    pi_err = high[H_PI : H_PI + 13] - pi_true
    out[51] = math.sqrt(dot(fns, pi_err, pi_err)) if adaptive else np.nan
    eta = np.empty(3)
    matvec(fns, truth_j, tensions_d, eta)
    eta = mu - eta
    out[52] = math.sqrt(dot(fns, eta, eta))
    sigma = high[H_SIGMA : H_SIGMA + 3].copy()
    out[53] = math.sqrt(dot(fns, sigma, sigma))
    out[54] = high[H_VS] if law[L_KIND] == THEOREM2 else np.nan
    out[55] = 1.0 if feasible else 0.0
