"""The built-in CDSM controllers compiled, for the compiled tick (`sim.cdsm.tick_kernel`).

The Python classes (`high_level.AdaptiveRobust` and `Pid`, `tension_control.TensionController`,
`distribution.TensionDistributor`) are the reference a plug-in author reads and copies; this module
is their twin on packed arrays and must agree with them to the last bit: the closed loop turns a
last-bit difference into a one-quantum load-cell reading within a second or two (tests/golden). So
every operation is written in numpy's order, and every product or factorisation numpy computes with
BLAS or LAPACK is computed here by the same library call (numpy_blas.py). The regressor, the nominal
routing and the active-set enumeration are the very kernels the Python classes call.

`controller_tick` sees what the Python controllers see: measurements, the reference, the nominal
routing and the nominal actuator values; never the plant. `pack` returns None for anything but the
built-in classes (a plug-in, a subclass): such a run takes the Python tick.
"""

from __future__ import annotations

import math

import numpy as np

from cdm_console.control.cdsm.distribution import TensionDistributor
from cdm_console.control.cdsm.distribution_kernel import clip, solve_distribution
from cdm_console.control.cdsm.high_level import AdaptiveRobust, Pid
from cdm_console.control.cdsm.numpy_blas import dot, matvec, matvec_transposed
from cdm_console.control.cdsm.tension_control import TensionController
from cdm_console.jit import register_jitable
from cdm_console.model.cdsm.regressor import regressor
from cdm_console.model.cdsm.routing_kernel import evaluate_routing

THEOREM1, THEOREM2, PID = 1, 2, 3
# law array: the high-level gains
L_KIND, L_LAMBDA, L_KD, L_RHO, L_EPS1, L_EPS2, L_BETA0, L_BETA, L_LAMBDA_S, L_VS_MAX = 0, 1, 2, 5, 6, 7, 8, 9, 10, 11
L_KPI, L_KP, L_KI, L_KDD = 12, 25, 28, 31
LAW_SIZE = 34
# high-level state: pi_hat, varsigma_hat, sigma, the PID's integral
H_PI, H_VS, H_SIGMA, H_INTEGRAL = 0, 13, 14, 17
HIGH_SIZE = 20
# tension loop: gains (K_s, Lambda1, K_r); state rows z, integral, e(0); integer state (last active set, e(0) set)
LOW_KS, LOW_LAMBDA1, LOW_KR = range(3)
LOW_Z, LOW_INTEGRAL, LOW_ERROR0 = range(3)
I_LAST, I_HAS_ERROR0 = range(2)


@register_jitable
def _sign(x):  # pragma: no cover - compiled
    """np.sign of one value."""
    if x > 0.0:
        return 1.0
    if x < 0.0:
        return -1.0
    return x  # 0.0 and NaN


@register_jitable
def adaptive_mu(fns, law, lengths, high, pi_low, pi_high, q, qd, ref_q, ref_qd, ref_qdd, dt, mu):  # pragma: no cover
    """`AdaptiveRobust.step`: mu into `mu`, then the Euler step of the adaptive laws in `high`."""
    lam = law[L_LAMBDA]
    e = ref_q - q
    ed = ref_qd - qd
    sigma = ed + lam * e
    qd_r = ref_qd + lam * e
    qdd_r = ref_qdd + lam * ed
    phi = regressor(lengths, q, qd, qd_r, qdd_r)
    norm = math.sqrt(dot(fns, sigma, sigma))
    if law[L_KIND] == THEOREM1:
        den = norm if norm >= law[L_EPS1] else law[L_EPS1]
        omega = law[L_RHO] * sigma / den
    else:
        vs = high[H_VS]
        omega = vs * vs * sigma / (norm * vs + law[L_EPS2])
    pi_hat = high[H_PI : H_PI + 13].copy()
    matvec(fns, phi, pi_hat, mu)
    for j in range(3):
        mu[j] = mu[j] + law[L_KD + j] * sigma[j] + omega[j]
    gradient = np.empty(13)
    matvec_transposed(fns, phi, sigma, gradient)
    for i in range(13):
        kpi_inv = 1.0 / law[L_KPI + i]
        if law[L_KIND] == THEOREM1:
            high[H_PI + i] = pi_hat[i] + dt * kpi_inv * gradient[i]
        else:
            value = pi_hat[i] + dt * (kpi_inv * (gradient[i] - law[L_BETA0] * pi_hat[i]))
            high[H_PI + i] = clip(value, pi_low[i], pi_high[i])
    if law[L_KIND] == THEOREM2:
        vs_rate = (norm - law[L_BETA] * high[H_VS]) / law[L_LAMBDA_S]
        value = high[H_VS] + dt * vs_rate
        if value < 0.0:
            value = 0.0
        if law[L_VS_MAX] < value:
            value = law[L_VS_MAX]
        high[H_VS] = value
    high[H_SIGMA : H_SIGMA + 3] = sigma


@register_jitable
def pid_mu(law, high, q, qd, ref_q, ref_qd, dt, mu):  # pragma: no cover - compiled
    """`Pid.step`: mu into `mu`; the integral advances over `dt`."""
    for j in range(3):
        e = ref_q[j] - q[j]
        ed = ref_qd[j] - qd[j]
        high[H_INTEGRAL + j] = high[H_INTEGRAL + j] + dt * e
        high[H_SIGMA + j] = ed
        mu[j] = law[L_KP + j] * e + law[L_KI + j] * high[H_INTEGRAL + j] + law[L_KDD + j] * ed


@register_jitable
def tension_torques(low, low_state, istate, desired, measured, slider_velocity, slider_acceleration, dt, lead,
                    slider_mass, slider_damping, torque):  # pragma: no cover - compiled
    """`TensionController.step`: motor torques into `torque` (nominal actuator values)."""
    ks1, lam1, kr = low[LOW_KS] + 1.0, low[LOW_LAMBDA1], low[LOW_KR]
    error = desired - measured
    if istate[I_HAS_ERROR0] == 0:
        low_state[LOW_ERROR0] = error
        istate[I_HAS_ERROR0] = 1
    z, integral = low_state[LOW_Z], low_state[LOW_INTEGRAL]
    for i in range(error.shape[0]):
        zeta = ks1 * (error[i] - low_state[LOW_ERROR0, i]) + integral[i]
        integral[i] = integral[i] + dt * (ks1 * lam1 * error[i] + 2.0 * kr * _sign(error[i]))
        z[i] = z[i] + dt * zeta
        friction_estimate = lead * (slider_mass * slider_acceleration[i] + slider_damping * slider_velocity[i])
        torque[i] = lead * (desired[i] + z[i]) + friction_estimate


@register_jitable
def controller_tick(fns, lwork, law, lengths, high, pi_low, pi_high, low, low_state, istate, sets, sizes,
                    nominal_bodies, nominal_local, nominal_entry, nominal_mu, nominal_v_sat, paid_out, t_min, t_max,
                    lead, slider_mass, slider_damping, q_m, qd_m, xd_m, tension_m, ref_q, ref_qd, ref_qdd, dt,
                    mu, tensions_d, slider_acc_ff, torque):  # pragma: no cover - compiled
    """One tick of the built-in controllers from measurements and nominal knowledge only: mu, the desired
    tensions (eq. 17 with the nominal J_hat), the slider acceleration the plan requires and the motor torques.
    Returns (feasible, ok); ok False where numpy's SVD would raise (then nothing changed; the caller runs Python)."""
    nominal = evaluate_routing(q_m, qd_m, lengths, nominal_bodies, nominal_local, nominal_entry, nominal_mu,
                               nominal_v_sat, paid_out)
    saved, saved_last = high.copy(), istate[I_LAST]
    if law[L_KIND] == PID:
        pid_mu(law, high, q_m, qd_m, ref_q, ref_qd, dt, mu)
    else:
        adaptive_mu(fns, law, lengths, high, pi_low, pi_high, q_m, qd_m, ref_q, ref_qd, ref_qdd, dt, mu)
    feasible, last, ok = solve_distribution(fns, lwork, nominal[8], mu, t_min, t_max, sets, sizes, istate[I_LAST],
                                            tensions_d)
    if not ok:
        high[:] = saved
        istate[I_LAST] = saved_last
        return False, False
    istate[I_LAST] = last
    matvec(fns, -nominal[7], ref_qdd, slider_acc_ff)
    tension_torques(low, low_state, istate, tensions_d, tension_m, xd_m, slider_acc_ff, dt, lead, slider_mass,
                    slider_damping, torque)
    return feasible, True


def pack(high: object, low: object, distributor: object) -> tuple[np.ndarray, ...] | None:
    """(law, high state, pi_low, pi_high, low gains, low state, integer state) of the built-in controllers,
    or None for any other controller (it runs in Python)."""
    built_in = type(high) is Pid or (type(high) is AdaptiveRobust and high.theorem in (1, 2))
    if not built_in or type(low) is not TensionController or type(distributor) is not TensionDistributor:
        return None
    law, state = np.zeros(LAW_SIZE), np.zeros(HIGH_SIZE)
    pi_low, pi_high = np.full(13, -np.inf), np.full(13, np.inf)
    g = high.gains
    if type(high) is Pid:
        law[L_KIND] = PID
        for j in range(3):
            law[L_KP + j], law[L_KI + j], law[L_KDD + j] = g[f"Kp_{j + 1}"], g[f"Ki_{j + 1}"], g[f"Kd_{j + 1}"]
        state[H_INTEGRAL : H_INTEGRAL + 3] = high.integral
    else:
        law[L_KIND] = THEOREM1 if high.theorem == 1 else THEOREM2
        law[L_LAMBDA] = g["Lambda"]
        law[L_KD : L_KD + 3] = [g[f"KD_{j}"] for j in (1, 2, 3)]
        law[L_KPI : L_KPI + 13] = [g[f"Kpi_{i}"] for i in range(1, 14)]
        for index, name in ((L_RHO, "rho"), (L_EPS1, "eps1"), (L_EPS2, "eps2"), (L_BETA0, "beta0"), (L_BETA, "beta"),
                            (L_LAMBDA_S, "lambda_s")):
            law[index] = g.get(name, 0.0)
        law[L_VS_MAX] = high.varsigma_max
        state[H_PI : H_PI + 13], state[H_VS] = high.pi_hat, high.varsigma_hat
        pi_low[:], pi_high[:] = high.pi_low, high.pi_high
    state[H_SIGMA : H_SIGMA + 3] = high.sigma
    gains = np.array([low.gains["K_s"], low.gains["Lambda1"], low.gains["K_r"]])
    low_state = np.zeros((3, 6))
    low_state[LOW_Z], low_state[LOW_INTEGRAL] = low.z, low.integral
    if low.error0 is not None:
        low_state[LOW_ERROR0] = low.error0
    istate = np.array([distributor._last, int(low.error0 is not None)], dtype=np.int64)
    return law, state, pi_low, pi_high, gains, low_state, istate


def unpack(high: AdaptiveRobust | Pid, low: TensionController, distributor: TensionDistributor,
           packed: tuple[np.ndarray, ...]) -> None:
    """Hand the compiled tick's controller state back to the Python objects."""
    _, state, _, _, _, low_state, istate = packed
    high.sigma = state[H_SIGMA : H_SIGMA + 3].copy()
    if isinstance(high, Pid):
        high.integral = state[H_INTEGRAL : H_INTEGRAL + 3].copy()
    else:
        high.pi_hat, high.varsigma_hat = state[H_PI : H_PI + 13].copy(), float(state[H_VS])
    low.z, low.integral = low_state[LOW_Z].copy(), low_state[LOW_INTEGRAL].copy()
    low.error0 = low_state[LOW_ERROR0].copy() if istate[I_HAS_ERROR0] else None
    distributor._last = int(istate[I_LAST])
