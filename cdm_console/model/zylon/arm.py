"""The rigid six-module arm in Pinocchio: M(q), C(q,q̇)q̇ + g(q), g(q), U_g(q) and the bound α of (7).

Sign conventions are the paper's (5)-(6): M q̈ + C q̇ + g = τ with g = ∂U_g/∂q, which is exactly
Pinocchio's `rnea(q, 0, 0)` and `computePotentialEnergy`. The plant's integrator takes M and
C q̇ + g from `rigid_body`, the planar-chain parameters identified from this model's rnea when the
arm is built and checked there against its crba and aba (model/planar_rigid_body.py).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from cdm_console.model.planar_rigid_body import identify
from cdm_console.model.zylon.description import ArmGeometry
from cdm_console.model.zylon.urdf import TIP_FRAME, build_urdf


class RigidArm:
    """Rigid-body dynamics of the arm; one Pinocchio model and data, reused on every call."""

    def __init__(self, geo: ArmGeometry) -> None:
        self.geometry = geo
        self.model = pin.buildModelFromXML(build_urdf(geo))
        self.model.gravity = pin.Motion(np.array([0.0, 0.0, -geo.gravity_m_s2, 0.0, 0.0, 0.0]))
        self.data = self.model.createData()
        self._tip_id = self.model.getFrameId(TIP_FRAME)
        self.lengths_m = np.asarray(geo.link_length_m, dtype=float)
        # every joint turns about the world's +y: a positive angle lowers the link, so the plane's y
        # is the world's down and gravity points along the plane's +y
        self.plane_gravity_m_s2 = -geo.gravity_m_s2
        self.rigid_body = identify(self.model, self.lengths_m, self.plane_gravity_m_s2)
        """pi of the planar chain (model/planar_rigid_body.py), identified from this model and checked."""

    @property
    def n(self) -> int:
        """Number of joints."""
        return self.model.nv

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q) (symmetric, both triangles filled); a view into Pinocchio's data, valid until the next call."""
        return pin.crba(self.model, self.data, q)

    def nonlinear_effects(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """C(q, q̇)q̇ + g(q)."""
        return pin.nonLinearEffects(self.model, self.data, q, v)

    def gravity(self, q: np.ndarray) -> np.ndarray:
        """g(q) = ∂U_g/∂q (eq. 6), by the recursive Newton-Euler algorithm (as the N_x block, eq. 15)."""
        return pin.computeGeneralizedGravity(self.model, self.data, q).copy()

    def gravity_jacobian(self, q: np.ndarray) -> np.ndarray:
        """∂g/∂q at q (Pinocchio's analytical derivative)."""
        return pin.computeGeneralizedGravityDerivatives(self.model, self.data, q).copy()

    def potential_energy(self, q: np.ndarray) -> float:
        """U_g(q) (J), zero with every CoM at the height of joint 1."""
        return float(pin.computePotentialEnergy(self.model, self.data, q))

    def kinetic_energy(self, q: np.ndarray, v: np.ndarray) -> float:
        """½ q̇ᵀM(q)q̇ (J)."""
        return float(pin.computeKineticEnergy(self.model, self.data, q, v))

    def chain_points(self, q: np.ndarray) -> np.ndarray:
        """(n+1, 3) world positions of the joint axes, then the tip."""
        pin.framesForwardKinematics(self.model, self.data, q)
        joints = [self.data.oMi[i].translation.copy() for i in range(1, self.model.njoints)]
        return np.array([*joints, self.data.oMf[self._tip_id].translation.copy()])

    def tip_jacobian(self, q: np.ndarray) -> np.ndarray:
        """(3, n) linear Jacobian of the tip point, world-aligned axes."""
        j = pin.computeFrameJacobian(self.model, self.data, q, self._tip_id, pin.LOCAL_WORLD_ALIGNED)
        return j[:3].copy()

    def link_rotations(self) -> list[np.ndarray]:
        """World rotation of each module after the last `chain_points` call."""
        return [self.data.oMi[i].rotation.copy() for i in range(1, self.model.njoints)]


def gravity_lipschitz_bound(geo: ArmGeometry) -> float:
    """α of (7): max over all q of ‖∂g/∂q‖₂, in closed form for a planar serial chain (N·m/rad).

    Rotating joint j turns the sub-chain beyond max(i, j) rigidly, so |∂g_i/∂q_j| ≤ B_ij =
    g Σ_{k ≥ max(i,j)} m_k d_k,max(i,j), with d the distance from that joint to CoM k along a
    straight chain. Equality holds for all (i, j) at once, with equal signs, when the arm is
    straight and vertical; since ‖A‖₂ ≤ ‖B‖₂ for |A| ≤ B entrywise, α = ‖B‖₂ exactly.
    """
    n = geo.n
    joint_x = np.concatenate(([0.0], np.cumsum(geo.link_length_m)[:-1]))
    com_x = joint_x + geo.com_m
    b = np.zeros((n, n))
    for i in range(n):
        for j in range(n):
            top = max(i, j)
            b[i, j] = geo.gravity_m_s2 * float(np.sum(geo.mass_kg[top:] * (com_x[top:] - joint_x[top])))
    return float(np.linalg.norm(b, 2))
