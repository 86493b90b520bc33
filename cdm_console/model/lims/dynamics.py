"""Rigid-body dynamics of the LIMS elbow through Pinocchio.

The rolling elbow is built as two independent revolute joints (URDF mimic ignored) and projected
onto the single joint angle theta with the constant coupling G = [1/2, 1/2]^T:

    J(theta)        = G^T M(G theta) G
    h(theta, dth)   = G^T nle(G theta, G dth)      (= C(theta, dth) dth + g(theta))

Sign convention: theta > 0 lowers the forearm; g(theta) = dV/dtheta, so the equation of motion
is J th'' + B0 th' + h = tau (the Appendix's form, eq. 3).

The plant integrates the series identified from this model (`ElbowDynamics.series`), which are
stored once per URDF, link and load (model/derived_store.py): a run of an unchanged model loads
them and builds the Pinocchio model only for what needs it live (energy, the console's view, the
scripted hand, the stick).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import astuple, dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from cdm_console.model.derived_store import derived
from cdm_console.model.lims.description import LimsDescription
from cdm_console.model.lims.trig_series import SeriesError, TrigSeries, identify
from cdm_console.model.robot_file import RobotFileError
from cdm_console.model.urdf_file import read_urdf_model, read_urdf_text

if TYPE_CHECKING:
    import pinocchio as pin

FOREARM_JOINT = "elbow_2"
TIP_FRAME = "tip"
URDF_JOINTS = ("elbow_1", "elbow_2")


def build_model(description: LimsDescription, load_kg: float = 0.0) -> pin.Model:
    """The 2-joint Pinocchio model from the URDF, with a point load at the tip when `load_kg` > 0."""
    import pinocchio as pin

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


SERIES_NAMES = ("inertia", "gravity", "coriolis", "tip_x", "tip_z")


@dataclass
class ElbowDynamics:
    """Projected 1-DOF dynamics J(theta), h(theta, dtheta), tip kinematics, energy of the elbow carrying
    `load_kg` at its tip; the Pinocchio model is built on first use."""

    description: LimsDescription
    load_kg: float = 0.0

    def __post_init__(self) -> None:
        self._q = np.zeros(2)
        self._v = np.zeros(2)

    @cached_property
    def model(self) -> pin.Model:
        """The Pinocchio model (`build_model`), checked against the robot file when built."""
        return build_model(self.description, self.load_kg)

    @cached_property
    def data(self) -> pin.Data:
        """The model's workspace, reused by every call."""
        return self.model.createData()

    @cached_property
    def tip_frame(self) -> int:
        """The model's index of the tip frame."""
        return self.model.getFrameId(TIP_FRAME)

    @cached_property
    def terms_fast(self) -> Callable[[float, float], tuple[float, float]]:
        """`terms` as a closure over Pinocchio's model and data: the identification calls it thousands of times."""
        return self._make_terms()

    def terms(self, theta: float, dtheta: float) -> tuple[float, float]:
        """(J(theta), h(theta, dtheta)) with h = C(theta, dtheta) dtheta + g(theta)."""
        return self.terms_fast(theta, dtheta)

    def _make_terms(self) -> Callable[[float, float], tuple[float, float]]:
        import pinocchio as pin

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
        import pinocchio as pin

        q, data, tip = self._q, self.data, self.tip_frame
        q[0] = q[1] = 0.5 * theta
        pin.computeJointJacobians(self.model, data, q)
        pin.updateFramePlacements(self.model, data)
        jac = pin.getFrameJacobian(self.model, data, tip, pin.LOCAL_WORLD_ALIGNED)
        return data.oMf[tip].translation.copy(), 0.5 * (jac[:3, 0] + jac[:3, 1])

    def forearm_points(self, theta: float, *local: np.ndarray) -> list[np.ndarray]:
        """World positions (m) of the points `local` (m) of the forearm's joint frame (one kinematics pass for all)."""
        import pinocchio as pin

        model, data = self.model, self.data
        pin.forwardKinematics(model, data, np.array([0.5 * theta, 0.5 * theta]))
        placement = data.oMi[model.getJointId(FOREARM_JOINT)]
        return [placement.act(point) for point in local]

    def potential_energy(self, theta: float) -> float:
        """Gravitational potential energy V(theta) (J), Pinocchio's datum."""
        import pinocchio as pin

        q = self._q
        q[0] = q[1] = 0.5 * theta
        return float(pin.computePotentialEnergy(self.model, self.data, q))

    @cached_property
    def _model_inputs(self) -> tuple[str | float, ...]:
        """Everything `build_model` reads: the URDF, the link it is checked against and the load."""
        d = self.description
        return read_urdf_text(d.urdf_path, d.path), d.h_m, d.tip_distance_m, *astuple(d.link), self.load_kg

    @cached_property
    def series(self) -> ElbowSeries:
        """J, g, c and the tip position as trigonometric series identified from the Pinocchio model, loaded
        when stored for this URDF, link and load."""
        arrays = derived("lims-elbow", self._model_inputs, self._identify_series)
        return ElbowSeries(*(TrigSeries(arrays[f"{name}.a"], arrays[f"{name}.b"]) for name in SERIES_NAMES))

    def stored_gravity(self, theta: float) -> float:
        """`gravity(theta)` from live Pinocchio, stored like the series: where a run starts at rest. (The
        series' g is an ulp away, and a closed loop with quantised sensors makes an ulp visible.)"""
        arrays = derived("lims-elbow-gravity", (*self._model_inputs, theta),
                            lambda: {"g": np.array([self.gravity(theta)])})
        return float(arrays["g"][0])

    def _identify_series(self) -> dict[str, np.ndarray]:
        """The series from live Pinocchio (each checked against it off the sampling grid), as named arrays."""
        inertia = identify(lambda th: self.terms(th, 0.0)[0], "J(theta)")
        gravity = identify(self.gravity, "g(theta)")
        coriolis = identify(lambda th: self.terms(th, 1.0)[1] - self.gravity(th), "c(theta)")
        for theta in (-1.1, 0.3, 1.4):
            quadratic = self.terms(theta, 2.0)[1] - self.gravity(theta)
            if abs(quadratic - 4.0 * coriolis(theta)) > 1e-10 * max(1.0, abs(quadratic)):
                raise SeriesError("h(theta, dtheta) - g(theta) is not quadratic in dtheta")
        tip_x = identify(lambda th: float(self.tip_kinematics(th)[0][0]), "tip x(theta)")
        tip_z = identify(lambda th: float(self.tip_kinematics(th)[0][2]), "tip z(theta)")
        series = dict(zip(SERIES_NAMES, (inertia, gravity, coriolis, tip_x, tip_z), strict=True))
        return {f"{name}.{part}": getattr(fit, part) for name, fit in series.items() for part in ("a", "b")}

    def urdf_joint_angles(self, theta: float) -> dict[str, float]:
        """URDF joint name -> angle for rendering (each elbow joint turns theta/2)."""
        return {name: 0.5 * theta for name in URDF_JOINTS}
