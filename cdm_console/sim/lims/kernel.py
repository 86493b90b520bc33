"""The LIMS elbow plant's hot path, compiled: drive loop at the drive rate, classic RK4 at the plant rate.

One call advances one control period (10 drive periods). The rigid-body terms come from the
Pinocchio-identified series of `trig_series` (J, g, c with h = g + c dtheta^2, tip position);
the cable, motor, friction, hand and stick laws are those documented in `sim.lims.plant`.

Packed arrays (indices are named by the constants below):
    plant   physical constants and switches          stick  stop state (in/out)
    series  rows J_a, J_b, g_a, g_b, c_a, c_b, x_a, x_b, z_a, z_b (zero-padded)
    hand    active, target x, target z, stiffness, damping
    encoder step (0 = ideal), last reading, has-last flag (in/out)
"""

from __future__ import annotations

import math

import numpy as np

from cdm_console.jit import njit
from cdm_console.model.lims.cables import cable_tensions, fkin_terms
from cdm_console.model.lims.drive import drive_torque
from cdm_console.model.lims.sensors import differenced_reading
from cdm_console.model.lims.trig_series import TrigSeries

# plant array
RHO, DRUM_INERTIA, DAMPING, STIFFNESS, PRETENSION = 0, 1, 2, 3, 4
FK_AMPLITUDE, FK_OFFSET, FK_RIPPLE = 5, 6, 7
JOINT_COULOMB, MOTOR_COULOMB, COULOMB_VELOCITY, MOTOR_HELD = 8, 9, 10, 11
PLANT_SIZE = 12
# stick array
STICK_ACTIVE, STICK_ANGLE, STICK_LEVER, STICK_STIFFNESS, STICK_DAMPING, STICK_SIGN = 0, 1, 2, 3, 4, 5
STICK_BROKEN, STICK_BREAK_FORCE, STICK_PEAK, STICK_BREAK_TIME = 6, 7, 8, 9
STICK_SIZE = 10
# encoder array
ENC_STEP, ENC_LAST, ENC_HAS_LAST = 0, 1, 2


@njit(cache=True, aot=("f8(f8, f8, f8[:])",))
def stick_force(theta: float, dtheta: float, stick: np.ndarray) -> float:
    """Normal force (N, >= 0) of the stick on the link: penalty spring-damper, only while pressed."""
    if stick[STICK_ACTIVE] == 0.0 or stick[STICK_BROKEN] != 0.0:
        return 0.0
    sign, lever = stick[STICK_SIGN], stick[STICK_LEVER]
    penetration = sign * (stick[STICK_ANGLE] - theta) * lever
    if penetration <= 0.0:
        return 0.0
    force = stick[STICK_STIFFNESS] * penetration - sign * stick[STICK_DAMPING] * dtheta * lever
    return force if force > 0.0 else 0.0


@njit(cache=True)
def derivative(theta: float, dtheta: float, q: float, dq: float, u: float, plant: np.ndarray,
               series: np.ndarray, hand: np.ndarray, stick: np.ndarray) -> tuple[float, float]:
    """(theta'', q'') of the rig (paper 000, eq. 3, with Hooke cables eq. 2 and the disturbances)."""
    phi = 0.5 * theta
    c1, s1 = math.cos(phi), math.sin(phi)
    ck, sk = 1.0, 0.0
    inertia, gravity, coriolis = series[0, 0], series[2, 0], series[4, 0]
    tip_x, tip_z, dtip_x, dtip_z = series[6, 0], series[8, 0], 0.0, 0.0
    for k in range(1, series.shape[1]):
        ck, sk = ck * c1 - sk * s1, sk * c1 + ck * s1
        inertia += series[0, k] * ck + series[1, k] * sk
        gravity += series[2, k] * ck + series[3, k] * sk
        coriolis += series[4, k] * ck + series[5, k] * sk
        tip_x += series[6, k] * ck + series[7, k] * sk
        tip_z += series[8, k] * ck + series[9, k] * sk
        dtip_x += 0.5 * k * (series[7, k] * ck - series[6, k] * sk)
        dtip_z += 0.5 * k * (series[9, k] * ck - series[8, k] * sk)

    rho = plant[RHO]
    fkin, slope = fkin_terms(plant[FK_AMPLITUDE], plant[FK_OFFSET], plant[FK_RIPPLE], theta, s1, c1)
    f1, f2 = cable_tensions(plant[STIFFNESS], plant[PRETENSION], rho, q - fkin)
    tension_difference = f1 - f2

    torque = rho * slope * tension_difference - plant[DAMPING] * dtheta
    if plant[JOINT_COULOMB] != 0.0:
        torque -= plant[JOINT_COULOMB] * math.tanh(dtheta / plant[COULOMB_VELOCITY])
    if hand[0] != 0.0:
        force_x = hand[3] * (hand[1] - tip_x) - hand[4] * dtip_x * dtheta
        force_z = hand[3] * (hand[2] - tip_z) - hand[4] * dtip_z * dtheta
        torque += dtip_x * force_x + dtip_z * force_z
    if stick[STICK_ACTIVE] != 0.0:
        torque += stick[STICK_SIGN] * stick_force(theta, dtheta, stick) * stick[STICK_LEVER]
    ddtheta = (torque - gravity - coriolis * dtheta * dtheta) / inertia
    if plant[MOTOR_HELD] != 0.0:
        return ddtheta, 0.0
    motor_torque = u - rho * tension_difference
    if plant[MOTOR_COULOMB] != 0.0:
        motor_torque -= plant[MOTOR_COULOMB] * math.tanh(dq / plant[COULOMB_VELOCITY])
    return ddtheta, motor_torque / plant[DRUM_INERTIA]


@njit(cache=True, aot=("f8(f8[:], f8, i8, i8, f8, f8[:], f8[:], f8[:,:], f8[:], f8[:], f8[:])",))
def advance(state: np.ndarray, t: float, periods: int, substeps: int, drive_period: float,
            command: np.ndarray, plant: np.ndarray, series: np.ndarray, hand: np.ndarray,
            stick: np.ndarray, encoder: np.ndarray) -> float:
    """Integrate `periods` drive periods from time t; updates state, stick, encoder; returns the new t."""
    th, dth, q, dq = state[0], state[1], state[2], state[3]
    command_time = t
    h = drive_period / substeps
    hh, h6 = 0.5 * h, h / 6.0
    for _ in range(periods):
        q_meas, dq_meas, last, has_last = differenced_reading(q, dq, encoder[ENC_STEP], encoder[ENC_LAST],
                                                              encoder[ENC_HAS_LAST] != 0.0, drive_period)
        encoder[ENC_LAST], encoder[ENC_HAS_LAST] = last, 1.0 if has_last else 0.0
        u = drive_torque(command, command_time, t, q_meas, dq_meas)
        for _ in range(substeps):
            a1, b1 = derivative(th, dth, q, dq, u, plant, series, hand, stick)
            th2, dth2, q2, dq2 = th + hh * dth, dth + hh * a1, q + hh * dq, dq + hh * b1
            a2, b2 = derivative(th2, dth2, q2, dq2, u, plant, series, hand, stick)
            th3, dth3, q3, dq3 = th + hh * dth2, dth + hh * a2, q + hh * dq2, dq + hh * b2
            a3, b3 = derivative(th3, dth3, q3, dq3, u, plant, series, hand, stick)
            th4, dth4, q4, dq4 = th + h * dth3, dth + h * a3, q + h * dq3, dq + h * b3
            a4, b4 = derivative(th4, dth4, q4, dq4, u, plant, series, hand, stick)
            th += h6 * (dth + 2.0 * (dth2 + dth3) + dth4)
            q += h6 * (dq + 2.0 * (dq2 + dq3) + dq4)
            dth += h6 * (a1 + 2.0 * (a2 + a3) + a4)
            dq += h6 * (b1 + 2.0 * (b2 + b3) + b4)
        t += drive_period
        if stick[STICK_ACTIVE] != 0.0:
            force = stick_force(th, dth, stick)
            if force > stick[STICK_PEAK]:
                stick[STICK_PEAK] = force
            if stick[STICK_BROKEN] == 0.0 and force > stick[STICK_BREAK_FORCE]:
                stick[STICK_BROKEN], stick[STICK_BREAK_TIME] = 1.0, t
    state[0], state[1], state[2], state[3] = th, dth, q, dq
    return t


def pack_series(j: TrigSeries, g: TrigSeries, c: TrigSeries, x: TrigSeries, z: TrigSeries) -> np.ndarray:
    """Rows J_a, J_b, g_a, g_b, c_a, c_b, x_a, x_b, z_a, z_b, zero-padded to a common length."""
    width = max(len(s.a) for s in (j, g, c, x, z))
    out = np.zeros((10, width))
    for row, s in enumerate((j, g, c, x, z)):
        out[2 * row, : len(s.a)] = s.a
        out[2 * row + 1, : len(s.b)] = s.b
    return out
