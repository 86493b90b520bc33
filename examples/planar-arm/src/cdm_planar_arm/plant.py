"""The plant: Pinocchio arm, two cable pairs and two servo motors, integrated with semi-implicit Euler.

It owns the truth (the URDF's inertias, robot.yaml's plant_truth, the load); nothing outside
reads it but the view and the recorder's 'truth.' columns.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cdm_planar_arm.cables import pair_energy, pair_tensions
from cdm_planar_arm.controller import ArmCommand
from cdm_planar_arm.description import PlanarArmDescription
from cdm_planar_arm.dynamics import ArmDynamics


@dataclass
class PlantState:
    """Joint angles and rates, motor angles and rates (rad, rad/s)."""

    theta: np.ndarray
    dtheta: np.ndarray
    q: np.ndarray
    dq: np.ndarray


class ArmPlant:
    """Advances the true arm by one control tick under a drive command and an external tip force."""

    def __init__(self, d: PlanarArmDescription, dynamics: ArmDynamics, stiffness: float, damping: float,
                 state: PlantState) -> None:
        self.d, self.dynamics, self.stiffness, self.damping, self.state = d, dynamics, stiffness, damping, state

    def stretch(self) -> np.ndarray:
        """s = r_m q - r_j theta per pair (m)."""
        return self.d.drum_radius_m * self.state.q - self.d.pulley_radius_m * self.state.theta

    def tensions(self) -> tuple[np.ndarray, np.ndarray]:
        """(T+, T-) per pair (N)."""
        return pair_tensions(self.stiffness, self.d.pretension_n, self.stretch())

    def energy(self) -> float:
        """Arm + motors + cables (J): conserved when nothing drives or damps the plant."""
        s = self.state
        motors = 0.5 * self.d.motor_inertia_kgm2 * float(s.dq @ s.dq)
        return self.dynamics.energy(s.theta, s.dtheta) + motors + pair_energy(self.stiffness, self.d.pretension_n,
                                                                              self.stretch())

    def advance(self, command: ArmCommand | None, tip_force_world_n: np.ndarray, dt: float, substeps: int) -> None:
        """One control period; `command` None leaves the motors unpowered."""
        d, s, h = self.d, self.state, dt / substeps
        _, jac = self.dynamics.tip_and_jacobian(s.theta)
        external = jac.T @ tip_force_world_n
        for _ in range(substeps):
            plus, minus = self.tensions()
            pull = plus - minus
            tau = d.pulley_radius_m * pull - self.damping * s.dtheta + external
            ddtheta = self.dynamics.forward(s.theta, s.dtheta, tau)
            u = np.zeros(2) if command is None else (
                command.torque_offset + command.kp * (command.q_d - s.q) - command.kd * s.dq)
            ddq = (u - d.drum_radius_m * pull - d.motor_viscous_nms * s.dq) / d.motor_inertia_kgm2
            s.dtheta = s.dtheta + h * ddtheta
            s.dq = s.dq + h * ddq
            s.theta = s.theta + h * s.dtheta
            s.q = s.q + h * s.dq
