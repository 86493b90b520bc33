"""Rigid-body dynamics of the arm with Pinocchio, built from the URDF the robot file names.

The plant integrates the rigid-body terms identified from this model's rnea and checked against
its aba (model/planar_rigid_body.py); the controllers never see it (they use the paper's regressor with their
own estimate of pi). The URDF is generated from the
robot file (urdf.py); `build_model` refuses one whose links disagree with the file. What the plant
takes from the model is stored once per URDF and links (`identified_arm`, model/derived_store.py).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from cdm_console.model.cdsm.description import CdsmDescription
from cdm_console.model.cdsm.regressor import GRAVITY_M_S2, N_PARAMS
from cdm_console.model.cdsm.urdf import JOINT_NAMES
from cdm_console.model.derived_store import derived
from cdm_console.model.planar_rigid_body import identify
from cdm_console.model.robot_file import RobotFileError
from cdm_console.model.urdf_file import read_urdf_model, read_urdf_text

if TYPE_CHECKING:
    import pinocchio as pin

URDF_TOLERANCE = 1e-5
"""Relative agreement required between URDF and robot file (the URDF keeps 6 significant digits)."""


def build_model(desc: CdsmDescription) -> pin.Model:
    """Pinocchio model of the three links, arm in the world's x-z plane, gravity -z."""
    model = read_urdf_model(desc.urdf_path, desc.file, JOINT_NAMES)
    model.gravity.linear = np.array([0.0, 0.0, -GRAVITY_M_S2])
    _check_urdf_matches(desc, model)
    return model


def identified_arm(desc: CdsmDescription) -> tuple[np.ndarray, np.ndarray]:
    """(the planar chain's identified pi, `link_parameters` without friction) of `build_model(desc)`, loaded when
    stored for this URDF and these links."""
    lengths = np.array(desc.arm.lengths_m)

    def from_pinocchio() -> dict[str, np.ndarray]:
        model = build_model(desc)
        return {"rigid_body": identify(model, lengths, GRAVITY_M_S2),
                "links": link_parameters(model, desc.arm.lengths_m, 0.0)}

    inputs = (read_urdf_text(desc.urdf_path, desc.file), desc.paper_pi(0.0), lengths, GRAVITY_M_S2)
    arrays = derived("cdsm-arm", inputs, from_pinocchio)
    return arrays["rigid_body"], arrays["links"]


def link_parameters(model: pin.Model, lengths_m: tuple[float, ...], friction: float) -> np.ndarray:
    """pi of (A5) read from the Pinocchio model: per link m, m a, m b, I + m (a^2 + b^2), then F.

    (a, b) is the CoM seen from the link's distal frame O_k (a along the link, b across it, the
    URDF's x and z), I the inertia about the CoM around the joint axis (the URDF's yy).
    """
    pi = np.empty(N_PARAMS)
    for k in range(3):
        inertia = model.inertias[k + 1]
        m = inertia.mass
        a, b = inertia.lever[0] - lengths_m[k], inertia.lever[2]
        pi[4 * k: 4 * k + 4] = (m, m * a, m * b, inertia.inertia[1, 1] + m * (a * a + b * b))
    pi[12] = friction
    return pi


def _check_urdf_matches(desc: CdsmDescription, model: pin.Model) -> None:
    """The URDF and robot.yaml must agree on every link: one truth, written twice for two readers."""
    expected = desc.paper_pi(0.0)
    found = link_parameters(model, desc.arm.lengths_m, 0.0)
    names = ("mass", "mass * com_z", "mass * com_x", "inertia_yy + mass * |com|^2")
    for i in range(12):
        if abs(found[i] - expected[i]) > URDF_TOLERANCE * max(1.0, abs(expected[i])):
            raise RobotFileError(
                f"{desc.file}: links.link{i // 4 + 1}: {names[i % 4]} = {expected[i]:g} (SI) disagrees with the URDF "
                f"{desc.urdf_path.name} ({found[i]:g}); regenerate it with python -m cdm_console.model.cdsm.urdf")
