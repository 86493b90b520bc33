"""The arm's rigid-body dynamics through Pinocchio, from the URDF (truth) or with nominal masses (knowledge)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from cdm_planar_arm.description import PlanarArmDescription

GRAVITY = np.array([0.0, 0.0, -9.81])


class ArmDynamics:
    """M, h = C q' + g, gravity, forward dynamics and the tip's position and Jacobian (world frame)."""

    def __init__(self, model: pin.Model, tip_frame: str) -> None:
        self.model = model
        self.model.gravity.linear = GRAVITY
        self.data = model.createData()
        self.tip = model.getFrameId(tip_frame)

    def forward(self, theta: np.ndarray, dtheta: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """theta'' (rad/s²) under joint torques tau (N·m)."""
        return pin.aba(self.model, self.data, theta, dtheta, tau)

    def gravity(self, theta: np.ndarray) -> np.ndarray:
        """g(theta) (N·m): the joint torques that hold the arm still."""
        return pin.computeGeneralizedGravity(self.model, self.data, theta).copy()

    def energy(self, theta: np.ndarray, dtheta: np.ndarray) -> float:
        """Kinetic plus potential energy (J)."""
        kinetic = pin.computeKineticEnergy(self.model, self.data, theta, dtheta)
        return float(kinetic + pin.computePotentialEnergy(self.model, self.data, theta))

    def tip_and_jacobian(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tip position (m, world) and its (3, 2) translational Jacobian."""
        pin.computeJointJacobians(self.model, self.data, theta)
        pin.updateFramePlacements(self.model, self.data)
        jac = pin.getFrameJacobian(self.model, self.data, self.tip, pin.LOCAL_WORLD_ALIGNED)[:3]
        return self.data.oMf[self.tip].translation.copy(), jac

    def joint_placements(self, theta: np.ndarray) -> list[pin.SE3]:
        """World placement of each joint's frame (after `forwardKinematics`)."""
        pin.forwardKinematics(self.model, self.data, theta)
        return [self.data.oMi[i] for i in range(1, self.model.njoints)]


def build_model(description: PlanarArmDescription, load_kg: float = 0.0,
                masses_kg: np.ndarray | None = None) -> pin.Model:
    """The URDF's model; `masses_kg` rescales each link (nominal knowledge); `load_kg` hangs at the tip."""
    model = pin.buildModelFromXML(description.urdf_path.read_text(encoding="utf-8"))
    if masses_kg is not None:
        for joint, mass in zip(range(1, model.njoints), masses_kg, strict=True):
            inertia = model.inertias[joint]
            model.inertias[joint] = pin.Inertia(mass, inertia.lever, inertia.inertia * (mass / inertia.mass))
    if load_kg > 0.0:
        frame = model.frames[model.getFrameId(description.tip_frame)]
        model.inertias[frame.parentJoint] += pin.Inertia(load_kg, frame.placement.translation, np.eye(3) * 1e-7)
    return model
