"""The proposed hierarchical adaptive controller (paper 000, eqs. 7, 8, 9, 11, 19).

Joint loop (reading of the garbled eqs. 8-9, stated in the issue and used here):
    tau_R = -A e - B e' + Y(th_d, th_d', th_d'') p_hat,           e = theta - theta_d
    p_hat' = -P^-1 Y^T (y1 + alpha y2),
    y1 = e'     if e' psi(tau_R) >= 0 else 0,   y2 = tanh(e) if tanh(e) psi >= 0 else 0,
    psi = tau_R - sigma(tau_R), sigma the saturation at +-tau_m (eq. 7).
Cable loop: q_d = sigma(tau_R) / (2 kbar (-dl/dtheta)) / rho + f_kin(theta)  (eq. 19),
    u = rho 2 k l_hat - K1 q~ - K2 q~' + J_rho q_d''  (eq. 11), l_hat = rho (q - f_kin(theta)).
"""

from __future__ import annotations

import math

from cdm_console.control.lims.base import ControlOutput, controller_params
from cdm_console.control.lims.cable_loop import CABLE_LOOP_PARAMS, KBAR_PARAM, MotorSetpoint
from cdm_console.control.lims.knowledge import ElbowKnowledge, Measurement
from cdm_console.control.trajectories import Reference
from cdm_console.jit import register_jitable
from cdm_console.params import Param, ParamSet

JOINT_LOOP_PARAMS: tuple[Param, ...] = (
    Param("A", 766.6, "N·m/rad", 0.0, 5000.0, 1.0, "Joint-loop position gain A (eq. 8)", group="joint loop"),
    Param("B", 9.43, "N·m·s/rad", 0.0, 100.0, 0.01, "Joint-loop velocity gain B (eq. 8)", group="joint loop"),
    Param("alpha", 100.0, "", 0.0, 1000.0, 1.0, "Weight of s(e) in the adaptive law (eq. 9), 1/s",
          group="adaptation"),
    Param("P1", 0.94, "", 1e-3, 1e3, 0.01, "Adaptation gain matrix P, entry for m e (eq. 9)", group="adaptation"),
    Param("P2", 2.35, "", 1e-3, 1e3, 0.01, "Adaptation gain matrix P, entry for m (eq. 9)", group="adaptation"),
    Param("P3", 47.18, "", 1e-3, 1e4, 0.01, "Adaptation gain matrix P, entry for m e^2 + J_c (eq. 9)",
          group="adaptation"),
    KBAR_PARAM,
)

PARAMS = controller_params(JOINT_LOOP_PARAMS, CABLE_LOOP_PARAMS)


@register_jitable
def saturate(value: float, bound: float) -> float:
    """sigma of eq. (7)."""
    return bound if value > bound else (-bound if value < -bound else value)


class ProposedController:
    """Anti-windup adaptive joint loop + decoupled cable loop."""

    name = "proposed"

    def __init__(self, knowledge: ElbowKnowledge, params: ParamSet, dt: float) -> None:
        self.knowledge, self.params, self.dt = knowledge, params, dt
        self.setpoint = MotorSetpoint(params, dt, knowledge.drum_inertia_kgm2)
        self.p_hat = knowledge.initial_parameters()
        self.configure()

    def configure(self) -> None:
        """Re-read the gains."""
        p = self.params
        self.a, self.b, self.alpha = p["A"], p["B"], p["alpha"]
        self.p_inv = (1.0 / p["P1"], 1.0 / p["P2"], 1.0 / p["P3"])
        self.kbar = p.si("kbar")
        self.setpoint.configure(p)

    def reset(self) -> None:
        """p_hat from the nominal parameters; the differentiator at rest on the first q_d."""
        self.p_hat = self.knowledge.initial_parameters()
        self.setpoint.reset()

    def step(self, measurement: Measurement, reference: Reference, tau_m: float) -> ControlOutput:
        """One joint-loop tick (1 kHz)."""
        kn = self.knowledge
        err = measurement.theta - reference.theta
        derr = measurement.dtheta - reference.dtheta
        y = kn.regressor(reference.theta, reference.dtheta, reference.ddtheta)
        p = self.p_hat
        tau_r = -self.a * err - self.b * derr + y[0] * p[0] + y[1] * p[1] + y[2] * p[2]
        sigma = saturate(tau_r, tau_m)
        psi = tau_r - sigma
        s = math.tanh(err)
        y1 = derr if derr * psi >= 0.0 else 0.0
        y2 = s if s * psi >= 0.0 else 0.0
        drive = y1 + self.alpha * y2
        for i in range(3):
            p[i] -= self.dt * self.p_inv[i] * y[i] * drive
        q_d = kn.motor_target(measurement.theta, sigma, self.kbar)
        deformation = kn.rho_m * (measurement.q - kn.kinematics.fkin(measurement.theta))
        command, _, ddq = self.setpoint.command(q_d, kn.rho_m * 2.0 * kn.stiffness_n_per_m * deformation)
        return ControlOutput(command, tau_r, sigma, q_d, ddq)
