"""Closed-loop plant integration: the arm (10), the cable pairs (2) and the affine law u(x), together.

The closed loop is stiff: K_p4 feeds q̇ straight into σ̇1, so cable stretch and link inertia form
lightly damped modes of 20 to about 1000 rad/s (real part −8.6/s with the paper's gains). We use
the linearly implicit midpoint rule: every linear term (cables, law, cable torque) is implicit at
the step's midpoint, so the scheme is A-stable and, for the linear part, maps a decreasing
quadratic Lyapunov function to a decreasing one; M(q) and C(q,q̇)q̇ + g(q) are evaluated at an
explicitly predicted midpoint (second order). The per-joint cable and law equations are
eliminated in closed form, leaving one 6×6 solve.

Two ways for the law to see the plant (the run's `sensing`): `continuous`, the paper's assumption
of an exact full-state measurement acting in continuous time, where the law is part of the
implicit linear terms; or `sampled`, where a `FullStateSensors` reading is taken at the start of
every step and the command u it gives is held over the step (zero-order hold), so the law acts on
a measurement only. In both cases the plant's cables and arm are integrated the same way.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cdm_console.control.zylon.full_state import AffineLaw
from cdm_console.control.zylon.gains import FullStateGains
from cdm_console.model.zylon.arm import RigidArm
from cdm_console.model.zylon.cable import CablePairs
from cdm_console.model.zylon.sensors import FullStateSensors
from cdm_console.sim.zylon import step_kernel


@dataclass
class PlantState:
    """x = (σ1, σ2, q, q̇), the true state of the plant (SI)."""

    sigma1: np.ndarray
    sigma2: np.ndarray
    q: np.ndarray
    v: np.ndarray


class ClosedLoopIntegrator:
    """Advances `PlantState` by steps of `dt_s` under a fixed affine law.

    Inside `advance` the state is one vector X = (σ1, σ2, q, q̇); per step, one product `A X + b`
    gives the eliminated σ increments, the linear part of the momentum equation and the midpoint
    q, and one product `B Y` applies the update once Δq̇ is solved (Python overhead dominates, so
    fewer, larger numpy operations are faster).
    """

    def __init__(self, arm: RigidArm, pairs: CablePairs, dt_s: float) -> None:
        self.arm = arm
        self.pairs = pairs
        self.dt_s = dt_s
        self._accel = np.zeros(arm.n)
        """q̈ of the last step, to predict the midpoint velocity."""
        self.external_torque_nm = np.zeros(arm.n)
        """Generalised force of external loads (the drag spring), held over the step."""
        self.sensors: FullStateSensors | None = None
        """Sampled sensing: the law reads these at every step and its command is held (None: continuous)."""
        self.last_measurement: np.ndarray | None = None
        """The latest sampled reading (sigma1, sigma2, q, q_dot), in sampled sensing."""
        self.last_command = np.zeros(arm.n)
        """The command u of the latest step, in sampled sensing."""

    def set_law(self, law: AffineLaw) -> None:
        """Use `law` from the next step on; precompute the matrices that depend only on gains.

        In sampled sensing the implicit part carries no law (zero gains) and the held command
        enters as the offset, linearly: b = b_per_u * u.
        """
        self._law = law
        if self.sensors is not None:
            zero = np.zeros(self.arm.n)
            self._matrices(AffineLaw(offset=np.ones(self.arm.n), gains=FullStateGains(zero, zero, zero, zero)))
            self._b_per_u = self._b.copy()
            return
        self._matrices(law)

    def _matrices(self, law: AffineLaw) -> None:
        p, g, h, n = self.pairs, law.gains, self.dt_s, self.arm.n
        # Closed-loop σ̇1 = a11 σ1 + a12 σ2 + a1v q̇ + a1q q + c1 (u substituted into (2)).
        a11 = -p.a1_per_s + p.stretch_per_m * g.kp1
        a12 = p.a3_per_s + p.stretch_per_m * g.kp2
        a1v = p.stretch_per_m * (p.radius_m + g.kp4)
        a1q = p.stretch_per_m * g.kp3
        c1 = -p.stretch_per_m * law.offset
        # σ2 increment: Δσ2 = s2 + t2 Δσ1, s2 = k2s σ1 − k22 σ2.
        den2 = 1.0 + 0.5 * h * p.a3_per_s
        k2s, k22, t2 = h * p.b1_per_s / den2, h * p.a3_per_s / den2, 0.5 * h * p.b1_per_s / den2
        # σ1 increment: Δσ1 = s1 + t1 Δq̇, s1 = k11 σ1 + k12 (σ2 + s2/2) + k1v q̇ + k1q q + k10.
        den1 = h / (1.0 - 0.5 * h * a11 - 0.5 * h * a12 * t2)
        k11, k12, k1q, k10 = den1 * a11, den1 * a12, den1 * a1q, den1 * c1
        k1v = den1 * (a1v + 0.5 * h * a1q)
        t1 = den1 * (0.5 * a1v + 0.25 * h * a1q)
        # Momentum: (M + diag(h r k1 t1 / 2)) Δq̇ = −h r k1 (σ1 + s1/2) − h (C q̇ + g − τ_ext).
        torque_gain = p.radius_m * p.k1_n
        eye, zero, d = np.eye(n), np.zeros((n, n)), np.diag
        row_s1 = np.hstack((d(k11 + 0.5 * k12 * k2s), d(k12 * (1.0 - 0.5 * k22)), d(k1q), d(k1v)))
        row_s2 = np.hstack((d(k2s), -d(k22), zero, zero))
        row_rhs = -h * np.hstack((d(torque_gain), zero, zero, zero)) - 0.5 * h * d(torque_gain) @ row_s1
        row_q_mid = np.hstack((zero, zero, eye, 0.5 * h * eye))
        self._a = np.vstack((row_s1, row_s2, row_rhs, row_q_mid))
        self._b = np.concatenate((k10, np.zeros(n), -0.5 * h * torque_gain * k10, np.zeros(n)))
        # ΔX from Y = (s1, s2, q̇, Δq̇): Δσ1 = s1 + t1Δq̇, Δσ2 = s2 + t2Δσ1, Δq = h q̇ + h/2 Δq̇, Δq̇.
        self._update = np.vstack((
            np.hstack((eye, zero, zero, d(t1))),
            np.hstack((d(t2), eye, zero, d(t2 * t1))),
            np.hstack((zero, zero, h * eye, 0.5 * h * eye)),
            np.hstack((zero, zero, zero, eye)),
        ))
        self._m_shift = d(0.5 * h * torque_gain * t1)

    def step(self, x: PlantState) -> None:
        """One step of `dt_s`, in place."""
        self.advance(x, 1)

    def advance(self, x: PlantState, steps: int) -> None:
        """`steps` steps of `dt_s`, in place, compiled (`step_kernel`); in sampled sensing one call per step."""
        n, h = self.arm.n, self.dt_s
        state = np.concatenate((x.sigma1, x.sigma2, x.q, x.v))
        a, b, update, shift, external = self._a, self._b, self._update, self._m_shift, self.external_torque_nm
        accel, sensors = self._accel, self.sensors
        out, v_mid = np.empty(4 * n), np.empty(n)
        terms = (self.arm.lengths_m, self.arm.plane_gravity_m_s2, self.arm.rigid_body)
        left = steps
        while left > 0:
            chunk = left
            if sensors is not None:
                y = self.last_measurement = sensors.read(state)
                self.last_command = u = self._law.command(y[:n], y[n : 2 * n], y[2 * n : 3 * n], y[3 * n :])
                b = self._b_per_u * np.tile(u, 4)
                chunk = 1
            done = step_kernel.advance(a, b, state, out, v_mid, accel, shift, external, update, h, *terms, chunk)
            left -= done
            if done < chunk:
                # gains outside (46) can make the shifted matrix indefinite: that step by a general solve
                mass, effects = step_kernel.midpoint_terms(out, v_mid, *terms)
                rhs = out[2 * n : 3 * n] - h * (effects - external)
                step_kernel.apply_update(out, np.linalg.solve(mass + shift, rhs), update, state, accel, h)
                left -= 1
        self._accel = accel
        x.sigma1[:], x.sigma2[:], x.q[:], x.v[:] = state[:n], state[n : 2 * n], state[2 * n : 3 * n], state[3 * n :]
