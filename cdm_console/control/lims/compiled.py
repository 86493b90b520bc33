"""The built-in LIMS controllers compiled, for the compiled tick (`sim.lims.tick`).

The Python classes (`proposed`, `pid`, `kinematics`) are the reference a plug-in author reads
and copies; this module is their twin in numba, on packed arrays, and must agree with them to the
last bit (tested on every experiment: the sliding-mode differentiator amplifies any rounding
difference). Both call the same laws (`saturate`, `elbow_regressor`, `motor_target`,
`levant_update`, `low_pass`, `fkin_terms`), so only the few lines of each `step` exist twice.

`pack` returns None for anything else (a plug-in, a subclass, a saved calibration's kinematics):
such a run takes the Python tick.
"""

from __future__ import annotations

import math

import numpy as np

from cdm_console.control.differentiator import levant_update, low_pass
from cdm_console.control.lims.kinematics import KinematicsController
from cdm_console.control.lims.knowledge import elbow_regressor, motor_target, nominal_dl_dtheta
from cdm_console.control.lims.pid import PidController
from cdm_console.control.lims.proposed import ProposedController, saturate
from cdm_console.jit import register_jitable
from cdm_console.model.lims.cables import FkinModel, fkin_terms

PROPOSED, PID, KINEMATICS = 0, 1, 2
KINDS = {ProposedController: PROPOSED, PidController: PID, KinematicsController: KINEMATICS}

# knowledge array
KN_RHO, KN_SEGMENTS, KN_D, KN_H, KN_STIFFNESS, KN_FK_AMPLITUDE, KN_FK_OFFSET, KN_FK_RIPPLE = range(8)
KNOWLEDGE_SIZE = 8
# gains array
(G_A, G_B, G_ALPHA, G_PINV0, G_PINV1, G_PINV2, G_KBAR, G_KP, G_KD, G_KI, G_K1, G_K2, G_LIPSCHITZ,
 G_LAM0, G_LAM1, G_LAM2, G_LAM3, G_SUBSTEPS, G_FILTER_TAU, G_DT, G_DRUM_INERTIA) = range(21)
GAINS_SIZE = 21
# state array
S_P0, S_P1, S_P2, S_INTEGRAL, S_Z0, S_Z1, S_Z2, S_Z3, S_FILTERED, S_FRESH = range(10)
STATE_SIZE = 10


@register_jitable
def _fkin(kn: np.ndarray, theta: float) -> float:
    return fkin_terms(kn[KN_FK_AMPLITUDE], kn[KN_FK_OFFSET], kn[KN_FK_RIPPLE], theta, math.sin(0.5 * theta),
                      math.cos(0.5 * theta))[0]


@register_jitable
def _setpoint(g: np.ndarray, s: np.ndarray, q_d: float, torque_offset: float) -> tuple[float, float, float]:
    """`MotorSetpoint.command`: (q_d, filtered q_d', u_ff) with J_rho q_d'' in the offset."""
    if s[S_FRESH] != 0.0:
        s[S_Z0], s[S_Z1], s[S_Z2], s[S_Z3] = q_d, 0.0, 0.0, 0.0
        s[S_FRESH] = 0.0
    s[S_Z0], s[S_Z1], s[S_Z2], s[S_Z3] = levant_update(s[S_Z0], s[S_Z1], s[S_Z2], s[S_Z3], q_d, g[G_LIPSCHITZ],
                                                       g[G_LAM0], g[G_LAM1], g[G_LAM2], g[G_LAM3], g[G_DT],
                                                       int(g[G_SUBSTEPS]))
    s[S_FILTERED] = low_pass(s[S_FILTERED], s[S_Z1], g[G_FILTER_TAU], g[G_DT])
    return q_d, s[S_FILTERED], torque_offset + g[G_DRUM_INERTIA] * s[S_Z2]


@register_jitable
def controller_step(kind: int, g: np.ndarray, s: np.ndarray, kn: np.ndarray, theta: float, dtheta: float, q: float,
                    theta_d: float, dtheta_d: float, ddtheta_d: float,
                    tau_m: float) -> tuple[float, float, float, float, float]:
    """One tick of controller `kind`: (q_d, dq_d, u_ff, joint torque, applied torque); updates s."""
    if kind == KINEMATICS:
        q_d, dq_d, u_ff = _setpoint(g, s, _fkin(kn, theta_d), 0.0)
        return q_d, dq_d, u_ff, math.nan, math.nan
    err = theta - theta_d
    derr = dtheta - dtheta_d
    dl = nominal_dl_dtheta(kn[KN_SEGMENTS], kn[KN_D], theta)
    if kind == PID:
        s[S_INTEGRAL] += err * g[G_DT]
        tau = -g[G_KP] * err - g[G_KD] * derr - g[G_KI] * s[S_INTEGRAL]
        q_d, dq_d, u_ff = _setpoint(g, s, motor_target(tau, g[G_KBAR], dl, kn[KN_RHO], _fkin(kn, theta)), 0.0)
        return q_d, dq_d, u_ff, tau, tau
    y0, y1, y2 = elbow_regressor(kn[KN_H], theta_d, dtheta_d, ddtheta_d)
    tau_r = -g[G_A] * err - g[G_B] * derr + y0 * s[S_P0] + y1 * s[S_P1] + y2 * s[S_P2]
    sigma = saturate(tau_r, tau_m)
    psi = tau_r - sigma
    tanh_err = math.tanh(err)
    rate_term = derr if derr * psi >= 0.0 else 0.0
    error_term = tanh_err if tanh_err * psi >= 0.0 else 0.0
    drive = rate_term + g[G_ALPHA] * error_term
    s[S_P0] -= g[G_DT] * g[G_PINV0] * y0 * drive
    s[S_P1] -= g[G_DT] * g[G_PINV1] * y1 * drive
    s[S_P2] -= g[G_DT] * g[G_PINV2] * y2 * drive
    q_d = motor_target(sigma, g[G_KBAR], dl, kn[KN_RHO], _fkin(kn, theta))
    deformation = kn[KN_RHO] * (q - _fkin(kn, theta))
    q_d, dq_d, u_ff = _setpoint(g, s, q_d, kn[KN_RHO] * 2.0 * kn[KN_STIFFNESS] * deformation)
    return q_d, dq_d, u_ff, tau_r, sigma


def pack(controller: object) -> tuple[int, np.ndarray, np.ndarray, np.ndarray] | None:
    """(kind, gains, state, knowledge) of a built-in controller with f_kin kinematics, else None."""
    kind = KINDS.get(type(controller))
    kinematics = controller.knowledge.kinematics  # type: ignore[attr-defined]
    if kind is None or type(kinematics) is not FkinModel:
        return None
    kn, sp = controller.knowledge, controller.setpoint  # type: ignore[attr-defined]
    knowledge = np.zeros(KNOWLEDGE_SIZE)
    knowledge[[KN_RHO, KN_SEGMENTS, KN_D, KN_H, KN_STIFFNESS]] = (kn.rho_m, kn.n_segments, kn.d_m, kn.h_m,
                                                                  kn.stiffness_n_per_m)
    knowledge[[KN_FK_AMPLITUDE, KN_FK_OFFSET, KN_FK_RIPPLE]] = kinematics.coefficients
    diff = sp.differentiator
    gains = np.zeros(GAINS_SIZE)
    gains[[G_K1, G_K2, G_LIPSCHITZ, G_SUBSTEPS, G_FILTER_TAU, G_DT, G_DRUM_INERTIA]] = (
        sp.k1, sp.k2, diff.lipschitz, diff.substeps, sp.velocity_filter.tau_s, sp.dt, sp.drum_inertia)
    gains[[G_LAM0, G_LAM1, G_LAM2, G_LAM3]] = diff.lambdas
    state = np.zeros(STATE_SIZE)
    state[[S_Z0, S_Z1, S_Z2, S_Z3]] = diff.z
    state[S_FILTERED], state[S_FRESH] = sp.velocity_filter.y, float(sp.fresh)
    if kind == PROPOSED:
        gains[[G_A, G_B, G_ALPHA, G_KBAR]] = controller.a, controller.b, controller.alpha, controller.kbar  # type: ignore[attr-defined]
        gains[[G_PINV0, G_PINV1, G_PINV2]] = controller.p_inv  # type: ignore[attr-defined]
        state[[S_P0, S_P1, S_P2]] = controller.p_hat  # type: ignore[attr-defined]
    elif kind == PID:
        gains[[G_KP, G_KD, G_KI, G_KBAR]] = controller.kp, controller.kd, controller.ki, controller.kbar  # type: ignore[attr-defined]
        state[S_INTEGRAL] = controller.integral  # type: ignore[attr-defined]
    return kind, gains, state, knowledge


def unpack(controller: object, kind: int, state: np.ndarray) -> None:
    """Write the compiled controller's state back into the Python controller (so either tick can follow)."""
    sp = controller.setpoint  # type: ignore[attr-defined]
    sp.differentiator.z = [float(v) for v in state[[S_Z0, S_Z1, S_Z2, S_Z3]]]
    sp.velocity_filter.y = float(state[S_FILTERED])
    sp.fresh = bool(state[S_FRESH])
    if kind == PROPOSED:
        controller.p_hat = [float(v) for v in state[[S_P0, S_P1, S_P2]]]  # type: ignore[attr-defined]
    elif kind == PID:
        controller.integral = float(state[S_INTEGRAL])  # type: ignore[attr-defined]
