"""PD with nominal gravity compensation, turned into motor set-points through the cable pairs.

Joint loop: tau_d = g_nom(theta) - Kp e - Kd e', e = theta - theta_d, clipped at +-tau_limit (below
2 r_j F0, so no cable of a pair goes slack). Cable loop: the motor angle at which the pair gives
tau_d, q_d = (r_j theta + tau_d / (2 k_nom r_j)) / r_m; the feed-forward u_ff = r_m 2 k_nom s_hat,
s_hat = r_m q - r_j theta, cancels the pair's pull on the motor as the encoders see it (the LIMS
cable loop's rho 2 k l_hat), and the drive servoes u = u_ff + K_m (q_d - q) - D_m q'.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cdm_console.api import Param, ParamSet
from cdm_planar_arm.description import PlanarArmDescription
from cdm_planar_arm.dynamics import ArmDynamics, build_model


@dataclass(frozen=True)
class ArmMeasurement:
    """Joint and motor encoders (rad, rad/s); no tensions."""

    theta: np.ndarray
    dtheta: np.ndarray
    q: np.ndarray
    dq: np.ndarray


@dataclass(frozen=True)
class ArmCommand:
    """What the drives receive each tick: set-points, feed-forward torques and the servo gains (SI)."""

    tau_d: np.ndarray
    q_d: np.ndarray
    torque_offset: np.ndarray
    kp: float
    kd: float


def controller_params(description: PlanarArmDescription) -> tuple[Param, ...]:
    """The gains, defaults from robot.yaml."""
    g = description.gains
    per_joint = []
    for i, joint in enumerate(description.joints, start=1):
        per_joint += [
            Param(f"kp{i}", float(g["kp"][i - 1]), "N·m/rad", 0.0, 500.0, 0.5, f"{joint}: position gain Kp",
                  group="joint loop"),
            Param(f"kd{i}", float(g["kd"][i - 1]), "N·m·s/rad", 0.0, 20.0, 0.05, f"{joint}: velocity gain Kd",
                  group="joint loop"),
            Param(f"tau_limit{i}", float(g["torque_limit"][i - 1]), "N·m", 0.1, 10.0, 0.1,
                  f"{joint}: bound on the commanded torque", group="joint loop"),
        ]
    return (
        *per_joint,
        Param("motor_kp", g["motor_kp"], "N·m/rad", 0.0, 20.0, 0.05, "Drive position gain", group="cable loop"),
        Param("motor_kd", g["motor_kd"], "N·m·s/rad", 0.0, 1.0, 0.005, "Drive velocity gain", group="cable loop"),
        Param("kbar", description.nominal_stiffness_n_per_m / 1e3, "N/mm", 1.0, 100.0, 0.5,
              "Nominal cable stiffness the set-point uses", group="cable loop"),
    )


class GravityPdController:
    """Knows the nominal masses, the radii and k_nom; sees only encoders."""

    name = "pd_gravity"

    def __init__(self, description: PlanarArmDescription, params: ParamSet) -> None:
        self.d, self.params = description, params
        self.nominal = ArmDynamics(build_model(description, masses_kg=description.nominal_masses_kg),
                                   description.tip_frame)
        self.configure()

    def configure(self) -> None:
        """Re-read the gains after a live change."""
        p = self.params
        self.kp = np.array([p["kp1"], p["kp2"]])
        self.kd = np.array([p["kd1"], p["kd2"]])
        self.limit = np.array([p["tau_limit1"], p["tau_limit2"]])
        self.kbar = p.si("kbar")

    def step(self, m: ArmMeasurement, theta_d: np.ndarray, dtheta_d: np.ndarray) -> ArmCommand:
        """One control tick."""
        tau = self.nominal.gravity(m.theta) - self.kp * (m.theta - theta_d) - self.kd * (m.dtheta - dtheta_d)
        tau = np.clip(tau, -self.limit, self.limit)
        r_j, r_m = self.d.pulley_radius_m, self.d.drum_radius_m
        q_d = (r_j * m.theta + tau / (2.0 * self.kbar * r_j)) / r_m
        pull = 2.0 * self.kbar * (r_m * m.q - r_j * m.theta)
        return ArmCommand(tau, q_d, r_m * pull, self.params["motor_kp"], self.params["motor_kd"])
