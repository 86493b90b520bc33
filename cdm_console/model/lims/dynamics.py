"""Rigid-body dynamics of the LIMS elbow through Pinocchio.

The rolling elbow is built as two independent revolute joints (URDF mimic ignored) and projected
onto the single joint angle theta with the constant coupling G = [1/2, 1/2]^T:

    J(theta)        = G^T M(G theta) G
    h(theta, dth)   = G^T nle(G theta, G dth)      (= C(theta, dth) dth + g(theta))

Sign convention: theta > 0 lowers the forearm; g(theta) = dV/dtheta, so the equation of motion
is J th'' + B0 th' + h = tau (the Appendix's form, eq. 3).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from cdm_console.model.lims.description import LimsDescription
from cdm_console.model.lims.trig_series import SeriesError, TrigSeries, identify
from cdm_console.model.robot_file import RobotFileError
from cdm_console.model.urdf_file import read_urdf_model

FOREARM_JOINT = "elbow_2"
TIP_FRAME = "tip"
URDF_JOINTS = ("elbow_1", "elbow_2")


def build_model(description: LimsDescription, load_kg: float = 0.0) -> pin.Model:
    """The 2-joint Pinocchio model from the URDF, with a point load at the tip when `load_kg` > 0."""
    model = read_urdf_model(description.urdf_path, description.path, URDF_JOINTS, mimic=False)
    forearm = model.getJointId(FOREARM_JOINT)
    joint_distance_m = float(np.linalg.norm(model.jointPlacements[forearm].translation))
    _check_urdf_matches(description, model.inertias[forearm], joint_distance_m)
    if load_kg > 0.0:
        load = pin.Inertia(load_kg, np.array([description.tip_distance_m, 0.0, 0.0]), np.zeros((3, 3)))
        model.inertias[forearm] = model.inertias[forearm] + load
    return model


def _check_urdf_matches(description: LimsDescription, inertia: pin.Inertia, joint_distance_m: float) -> None:
    """The URDF and robot.yaml must agree on the link: one truth, written twice for two readers."""
    link = description.link
    checks = {
        "geometry.h": (joint_distance_m, description.h_m),
        "link.mass": (inertia.mass, link.mass_kg),
        "link.com_distance": (inertia.lever[0], link.com_distance_m),
        "link.inertia_com": (inertia.inertia[1, 1], link.inertia_com_kgm2),
    }
    for field, (urdf_value, yaml_value) in checks.items():
        if abs(urdf_value - yaml_value) > 1e-9 * max(1.0, abs(yaml_value)):
            raise RobotFileError(
                f"{description.path}: {field}: {yaml_value:g} (SI) disagrees with the URDF "
                f"{description.urdf_path.name} ({urdf_value:g}); expected the same value in both"
            )


@dataclass(frozen=True)
class ElbowSeries:
    """The projected dynamics as series in theta/2: h(theta, dtheta) = g(theta) + c(theta) dtheta^2."""

    inertia: TrigSeries
    gravity: TrigSeries
    coriolis: TrigSeries
    tip_x: TrigSeries
    tip_z: TrigSeries


@dataclass
class ElbowDynamics:
    """Projected 1-DOF dynamics J(theta), h(theta, dtheta), tip kinematics, energy."""

    model: pin.Model

    def __post_init__(self) -> None:
        self.data = self.model.createData()
        self._q = np.zeros(2)
        self._v = np.zeros(2)
        self._tip = self.model.getFrameId(TIP_FRAME)
        self.terms_fast = self._make_terms()

    def terms(self, theta: float, dtheta: float) -> tuple[float, float]:
        """(J(theta), h(theta, dtheta)) with h = C(theta, dtheta) dtheta + g(theta)."""
        return self.terms_fast(theta, dtheta)

    def _make_terms(self) -> Callable[[float, float], tuple[float, float]]:
        """`terms` as a closure over Pinocchio's model and data: the plant calls it 40 000 times per second."""
        model, data, q, v = self.model, self.data, self._q, self._v
        crba, nle = pin.crba, pin.nonLinearEffects

        def terms(theta: float, dtheta: float) -> tuple[float, float]:
            q[0] = q[1] = 0.5 * theta
            v[0] = v[1] = 0.5 * dtheta
            # crba fills the upper triangle; .tolist() gives Python floats (numpy scalars are slow here).
            (m00, m01), (_, m11) = crba(model, data, q).tolist()
            n0, n1 = nle(model, data, q, v).tolist()
            return 0.25 * (m00 + 2.0 * m01 + m11), 0.5 * (n0 + n1)

        return terms

    def gravity(self, theta: float) -> float:
        """g(theta) = dV/dtheta."""
        return self.terms(theta, 0.0)[1]

    def tip_kinematics(self, theta: float) -> tuple[np.ndarray, np.ndarray]:
        """Tip position (world, m) and d(position)/d(theta) (m/rad), both 3-vectors."""
        q, data = self._q, self.data
        q[0] = q[1] = 0.5 * theta
        pin.computeJointJacobians(self.model, data, q)
        pin.updateFramePlacements(self.model, data)
        jac = pin.getFrameJacobian(self.model, data, self._tip, pin.LOCAL_WORLD_ALIGNED)
        return data.oMf[self._tip].translation.copy(), 0.5 * (jac[:3, 0] + jac[:3, 1])

    def potential_energy(self, theta: float) -> float:
        """Gravitational potential energy V(theta) (J), Pinocchio's datum."""
        q = self._q
        q[0] = q[1] = 0.5 * theta
        return float(pin.computePotentialEnergy(self.model, self.data, q))

    def series(self) -> ElbowSeries:
        """J, g, c and the tip position as trigonometric series identified from this Pinocchio model."""
        inertia = identify(lambda th: self.terms(th, 0.0)[0], "J(theta)")
        gravity = identify(self.gravity, "g(theta)")
        coriolis = identify(lambda th: self.terms(th, 1.0)[1] - self.gravity(th), "c(theta)")
        for theta in (-1.1, 0.3, 1.4):
            quadratic = self.terms(theta, 2.0)[1] - self.gravity(theta)
            if abs(quadratic - 4.0 * coriolis(theta)) > 1e-10 * max(1.0, abs(quadratic)):
                raise SeriesError("h(theta, dtheta) - g(theta) is not quadratic in dtheta")
        tip_x = identify(lambda th: float(self.tip_kinematics(th)[0][0]), "tip x(theta)")
        tip_z = identify(lambda th: float(self.tip_kinematics(th)[0][2]), "tip z(theta)")
        return ElbowSeries(inertia, gravity, coriolis, tip_x, tip_z)

    def urdf_joint_angles(self, theta: float) -> dict[str, float]:
        """URDF joint name -> angle for rendering (each elbow joint turns theta/2)."""
        return {name: 0.5 * theta for name in URDF_JOINTS}
