"""Computed torque for the LIMS elbow, against the nominal model, bounded by tau_m, through the cable loop.

Joint loop: tau = Y(theta, theta', a) p_nom with a = theta_d'' - Kp e - Kd e', e = theta - theta_d,
Kp = wn², Kd = 2 zeta wn (the nominal closed loop e'' + Kd e' + Kp e = 0), and p_nom the nominal
link parameters; sigma(tau) saturates it at +-tau_m. The defaults (wn = 85 rad/s, zeta = 0.52)
make J_nom Kp and J_nom Kd equal the proposed controller's A and B at the nominal J = 0.106 kg·m².
The cable loop is the shipped one: the motor target q_d that makes the cables produce sigma(tau),
plus the cable feed-forward rho 2 k l_hat.
"""

from __future__ import annotations

from cdm_console.api import (
    CABLE_LOOP_PARAMS,
    KBAR_PARAM,
    ControllerPlugin,
    ControlOutput,
    ElbowKnowledge,
    Measurement,
    MotorSetpoint,
    Param,
    ParamSet,
    Reference,
    saturate,
)

GAINS = (
    Param("wn", 85.0, "rad/s", 1.0, 200.0, 0.5, "Natural frequency of the nominal error dynamics (Kp = wn²)",
          group="joint loop"),
    Param("zeta", 0.52, "", 0.1, 3.0, 0.05, "Damping ratio of the nominal error dynamics (Kd = 2 zeta wn)",
          group="joint loop"),
)


class ComputedTorqueController:
    """Nominal-model computed torque, saturated at tau_m, over the shipped cable loop."""

    name = "computed_torque"

    def __init__(self, knowledge: ElbowKnowledge, params: ParamSet, dt: float) -> None:
        self.knowledge, self.params = knowledge, params
        self.p_nominal = knowledge.initial_parameters()
        self.setpoint = MotorSetpoint(params, dt, knowledge.drum_inertia_kgm2)
        self.configure()

    def configure(self) -> None:
        """Re-read the gains after a live change."""
        wn, zeta = self.params["wn"], self.params["zeta"]
        self.kp, self.kd = wn * wn, 2.0 * zeta * wn
        self.kbar = self.params.si("kbar")
        self.setpoint.configure(self.params)

    def reset(self) -> None:
        """No state but the cable loop's differentiator."""
        self.setpoint.reset()

    def step(self, measurement: Measurement, reference: Reference, tau_m: float) -> ControlOutput:
        """One joint-loop tick."""
        kn = self.knowledge
        err = measurement.theta - reference.theta
        derr = measurement.dtheta - reference.dtheta
        accel = reference.ddtheta - self.kp * err - self.kd * derr
        y = kn.regressor(measurement.theta, measurement.dtheta, accel)
        tau = sum(yi * pi for yi, pi in zip(y, self.p_nominal, strict=True))
        sigma = saturate(tau, tau_m)
        q_d = kn.motor_target(measurement.theta, sigma, self.kbar)
        deformation = kn.rho_m * (measurement.q - kn.kinematics.fkin(measurement.theta))
        command, _, ddq = self.setpoint.command(q_d, kn.rho_m * 2.0 * kn.stiffness_n_per_m * deformation)
        return ControlOutput(command, tau, sigma, q_d, ddq)


PLUGIN = ControllerPlugin(
    robot="lims_elbow",
    name="computed_torque",
    factory=ComputedTorqueController,
    params=(*GAINS, KBAR_PARAM, *CABLE_LOOP_PARAMS),
    presets={},
    description="Computed torque against the nominal model, bounded by tau_m, through the shipped cable loop",
)
