"""The LIMS control tick compiled: many ticks of `LimsSimulation.step` in one call, for the built-ins.

Each tick does what `LimsSimulation.step` does, in the same order and with the same arithmetic
(reference, encoders, controller, tensions, record row, delay line, plant, health), calling the
same laws; `sim.lims.compiled_run` packs the run, calls `run_ticks` and unpacks it, and a test
holds every recorded column of both ticks equal on every experiment.

Packed arrays (indices named below): `rig` the run's constants, `sensors` the two PC-side
encoders' state, `delay` the drive command delay line (ring buffer of rows q_d, dq_d, u_ff, K1,
K2) with `delay_state` (head, count), `hands` one row (active, x, z) per tick of the hand target.
"""

from __future__ import annotations

import math

import numpy as np

from cdm_console.control.lims.compiled import G_K1, G_K2, controller_step
from cdm_console.control.lims.knowledge import nominal_dl_dtheta
from cdm_console.control.trajectories import analytic_reference
from cdm_console.jit import njit
from cdm_console.model.lims.cables import cable_tensions, fkin_terms
from cdm_console.model.lims.sensors import differenced_reading, quantise
from cdm_console.sim.lims.kernel import advance, stick_force

# rig array
(R_TAU_M, R_MOTOR_OFFSET, R_TENSION_RESOLUTION, R_STIFFNESS, R_PRETENSION, R_RHO, R_FK_AMPLITUDE, R_FK_OFFSET,
 R_FK_RIPPLE, R_HAND_STIFFNESS, R_HAND_DAMPING, R_KN_SEGMENTS, R_KN_D, R_THETA_LIMIT, R_TENSION_LIMIT,
 R_DELAY_TICKS, R_PERIODS, R_SUBSTEPS, R_DRIVE_PERIOD, R_CONTROL_DT) = range(20)
RIG_SIZE = 20
# sensors array
J_STEP, J_LAST, J_HAS_LAST, M_STEP, M_LAST, M_HAS_LAST = range(6)
DELAY_CAPACITY = 32
# trajectory array: the arguments of analytic_reference before t
TRAJECTORY_SIZE = 8


@njit(cache=True)
def _tip(series: np.ndarray, theta: float) -> tuple[float, float, float, float]:
    """Tip (x, z) and d(x, z)/d theta from the identified series (rows 6-9)."""
    phi = 0.5 * theta
    c1, s1 = math.cos(phi), math.sin(phi)
    ck, sk = 1.0, 0.0
    x, z, dx, dz = series[6, 0], series[8, 0], 0.0, 0.0
    for k in range(1, series.shape[1]):
        ck, sk = ck * c1 - sk * s1, sk * c1 + ck * s1
        x += series[6, k] * ck + series[7, k] * sk
        z += series[8, k] * ck + series[9, k] * sk
        dx += 0.5 * k * (series[7, k] * ck - series[6, k] * sk)
        dz += 0.5 * k * (series[9, k] * ck - series[8, k] * sk)
    return x, z, dx, dz


@njit(cache=True)
def _truth_tensions(rig: np.ndarray, theta: float, q: float) -> tuple[float, float, float]:
    """True (F1, F2) and d f_kin / d theta of the plant at (theta, q)."""
    fkin, slope = fkin_terms(rig[R_FK_AMPLITUDE], rig[R_FK_OFFSET], rig[R_FK_RIPPLE], theta, math.sin(0.5 * theta),
                             math.cos(0.5 * theta))
    f1, f2 = cable_tensions(rig[R_STIFFNESS], rig[R_PRETENSION], rig[R_RHO], q - fkin)
    return f1, f2, slope


@njit(cache=True, aot=("Tuple((i8, f8))(i8, f8, f8[:], f8[:], i8, f8[:], f8[:], f8[:], f8[:], f8[:], f8[:,:], "
                       "i8[:], f8[:,:], f8[:,:], i8, f8[:], f8[:,:], f8[:], f8[:])",))
def run_ticks(n: int, t: float, x: np.ndarray, trajectory: np.ndarray, kind: int, gains: np.ndarray,
              control: np.ndarray, knowledge: np.ndarray, rig: np.ndarray, sensors: np.ndarray, delay: np.ndarray,
              delay_state: np.ndarray, hands: np.ndarray, record: np.ndarray, row0: int, plant: np.ndarray,
              series: np.ndarray, stick: np.ndarray, drive_encoder: np.ndarray) -> tuple[int, float]:
    """Run up to n ticks from time t; returns (ticks done, new t). Stops after a tick whose state is
    not finite or beyond the limits (the caller reports it)."""
    kind_code, n_steps = int(trajectory[0]), int(trajectory[7])
    hand = np.zeros(5)
    hand[3], hand[4] = rig[R_HAND_STIFFNESS], rig[R_HAND_DAMPING]
    command = np.zeros(5)
    delay_ticks = int(rig[R_DELAY_TICKS])
    tau_m = rig[R_TAU_M]
    for i in range(n):
        theta, dtheta, q, dq = x[0], x[1], x[2], x[3]
        theta_d, dtheta_d, ddtheta_d = analytic_reference(kind_code, trajectory[1], trajectory[2], trajectory[3],
                                                          trajectory[4], trajectory[5], trajectory[6], n_steps, t)
        theta_m, dtheta_m, last, has_last = differenced_reading(theta, dtheta, sensors[J_STEP], sensors[J_LAST],
                                                                sensors[J_HAS_LAST] != 0.0, rig[R_CONTROL_DT])
        sensors[J_LAST], sensors[J_HAS_LAST] = last, 1.0 if has_last else 0.0
        q_m, dq_m, last, has_last = differenced_reading(q, dq, sensors[M_STEP], sensors[M_LAST],
                                                        sensors[M_HAS_LAST] != 0.0, rig[R_CONTROL_DT])
        sensors[M_LAST], sensors[M_HAS_LAST] = last, 1.0 if has_last else 0.0
        raw = q_m + rig[R_MOTOR_OFFSET]
        q_d, dq_d, u_ff, tau_r, sigma = controller_step(kind, gains, control, knowledge, theta_m, dtheta_m, q_m,
                                                        theta_d, dtheta_d, ddtheta_d, tau_m)
        f1, f2, slope = _truth_tensions(rig, theta, q)
        f1_m, f2_m = quantise(f1, rig[R_TENSION_RESOLUTION]), quantise(f2, rig[R_TENSION_RESOLUTION])
        tau_hat = -nominal_dl_dtheta(rig[R_KN_SEGMENTS], rig[R_KN_D], theta_m) * (f1_m - f2_m)
        hand_force = 0.0
        hand[0], hand[1], hand[2] = hands[i, 0], hands[i, 1], hands[i, 2]
        if hand[0] != 0.0:
            tip_x, tip_z, dtip_x, dtip_z = _tip(series, theta)
            force_x = hand[3] * (hand[1] - tip_x) - hand[4] * (dtip_x * dtheta)
            force_z = hand[3] * (hand[2] - tip_z) - hand[4] * (dtip_z * dtheta)
            hand_force = math.sqrt(force_x * force_x + force_z * force_z)
        row = record[row0 + i]
        row[0], row[1], row[2], row[3] = t, theta_d, dtheta_d, ddtheta_d
        row[4], row[5], row[6], row[7], row[8] = theta_m, dtheta_m, q_m, raw, dq_m
        row[9], row[10], row[11], row[12] = f1_m, f2_m, tau_hat, q_m - q_d
        row[13], row[14], row[15], row[16], row[17], row[18] = q_d, dq_d, u_ff, tau_r, sigma, tau_m
        row[19], row[20], row[21], row[22], row[23], row[24] = theta, dtheta, q, dq, f1, f2
        row[25] = rig[R_RHO] * slope * (f1 - f2)
        row[26], row[27] = hand_force, stick_force(theta, dtheta, stick)
        head, count = delay_state[0], delay_state[1]
        slot = delay[(head + count) % DELAY_CAPACITY]
        slot[0], slot[1], slot[2], slot[3], slot[4] = q_d, dq_d, u_ff, gains[G_K1], gains[G_K2]
        count += 1
        command[:] = delay[head]
        if count > delay_ticks:
            head, count = (head + 1) % DELAY_CAPACITY, count - 1
        delay_state[0], delay_state[1] = head, count
        t = advance(x, t, int(rig[R_PERIODS]), int(rig[R_SUBSTEPS]), rig[R_DRIVE_PERIOD], command, plant, series,
                    hand, stick, drive_encoder)
        theta, dtheta, q, dq = x[0], x[1], x[2], x[3]
        if not (math.isfinite(theta) and math.isfinite(dtheta) and math.isfinite(q) and math.isfinite(dq)):
            return i + 1, t
        f1, f2, _ = _truth_tensions(rig, theta, q)
        if abs(theta) > rig[R_THETA_LIMIT] or max(f1, f2) > rig[R_TENSION_LIMIT]:
            return i + 1, t
    return n, t
