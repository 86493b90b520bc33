"""What the 3-DOF CDSM is: `robots/cdsm_3dof/robot.yaml` loaded into SI dataclasses.

Every number in the file is {value, unit, source}; its schema (`model/cdsm/schema.py`) refuses unknown
keys, wrong units, non-physical values and a number without a source.
The routing recipe of the file is expanded here into the 36 attachment points of `CableRouting`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from cdm_console.model.cdsm.geometry import ArmGeometry
from cdm_console.model.cdsm.regressor import paper_parameters
from cdm_console.model.cdsm.routing import CableRouting
from cdm_console.model.robot_file import load_validated
from cdm_console.resources import ROBOTS_DIR

ROBOT_DIR = ROBOTS_DIR / "cdsm_3dof"
@dataclass(frozen=True)
class Link:
    """Inertial data of one link (Table 2) in our link frame: origin at its joint, x along the link."""

    mass_kg: float
    inertia_zz: float
    """About the CoM, around the joint axis (the paper's I_yy)."""
    com_distal_m: tuple[float, float, float]
    """CoM seen from the distal frame O_k: (along a, across b, out of plane)."""


@dataclass(frozen=True)
class Actuator:
    """One ball-screw drive (Table 2 and eqs. 8-9), identical for all six cables."""

    lead_m_per_rad: float
    motor_inertia: float
    screw_inertia: float
    slider_mass_kg: float
    slider_damping: float

    @property
    def reflected_mass_kg(self) -> float:
        """Slider mass plus rotor and screw inertia seen at the slider, M_T + (J_m + J_s)/D^2."""
        return self.slider_mass_kg + (self.motor_inertia + self.screw_inertia) / self.lead_m_per_rad**2


@dataclass(frozen=True)
class CdsmDescription:
    """The robot as the file describes it (nominal routing; the plant perturbs its own copy)."""

    arm: ArmGeometry
    links: tuple[Link, Link, Link]
    off_axis_inertia_ratio: float
    routing: CableRouting
    actuator: Actuator
    cable_stiffness: float
    cable_damping: float
    joint_friction: float
    sensors: dict[str, float]
    control_period_s: float
    plant_step_s: float
    t_min: float
    t_max: float
    tension_alarm_margin: float
    tension_runaway_factor: float
    routing_error_m: float
    routing_error_seed: int
    path: dict[str, float]
    presets: dict[str, dict[str, Any]]
    file: Path
    """The robot file this was loaded from."""
    urdf_path: Path
    """The URDF named by the file (next to it); the plant's Pinocchio model is built from it."""

    def paper_pi(self, friction: float) -> np.ndarray:
        """pi (A5) of these links with joint viscous friction `friction`."""
        return paper_parameters(np.array([lk.mass_kg for lk in self.links]),
                                np.array([lk.com_distal_m[:2] for lk in self.links]),
                                np.array([lk.inertia_zz for lk in self.links]), friction)


def build_routing(r: dict[str, float], lengths: tuple[float, float, float]) -> CableRouting:
    """Expand the routing recipe (SI values) into six cables of six attachment points (see robot.yaml)."""
    neutral = [r["neutral_1"], r["neutral_2"], r["neutral_3"]]
    d, pitch = r["eyelet_depth"], r["guide_pitch"]
    arms = {1: (r["arm_link1_j1"],), 2: (r["arm_link2_j1"], r["arm_link2_j2"]),
            3: (r["arm_link3_j1"], r["arm_link3_j2"], r["arm_link3_j3"])}

    def behind(joint: int, depth: float, w: float) -> tuple[float, float]:
        """Point on the proximal body of `joint`, `depth` behind it along its neutral direction."""
        c, s = math.cos(neutral[joint - 1]), math.sin(neutral[joint - 1])
        origin = 0.0 if joint == 1 else lengths[joint - 2]
        return origin - c * depth - s * w, s * -depth + c * w

    bodies, points = [], []
    for link in (1, 2, 3):
        for side in (1.0, -1.0):
            w = [side * a for a in arms[link]]
            if link == 1:
                b = [0, 0, 0, 1, 1, 1]
                p = [behind(1, d + 2 * pitch, w[0]), behind(1, d + pitch, w[0]), behind(1, d, w[0]),
                     (d, w[0]), (d + pitch, w[0]), (d + 2 * pitch, w[0])]
            elif link == 2:
                b = [0, 0, 1, 1, 2, 2]
                p = [behind(1, d + pitch, w[0]), behind(1, d, w[0]), (d, w[0]), behind(2, d, w[1]),
                     (d, w[1]), (d + pitch, w[1])]
            else:
                b = [0, 1, 1, 2, 2, 3]
                p = [behind(1, d, w[0]), (d, w[0]), behind(2, d, w[1]), (d, w[1]), behind(3, d, w[2]), (d, w[2])]
            bodies.append(b)
            points.append(p)
    entry = np.tile([math.cos(neutral[0]), math.sin(neutral[0])], (6, 1))
    return CableRouting(np.array(bodies), np.array(points, dtype=float), entry,
                        mu=r["capstan_mu"], v_sat_m_s=r["capstan_v_sat"])


def perturbed(routing: CableRouting, std_m: float, seed: int) -> CableRouting:
    """The same routing with every attachment point moved by a seeded Gaussian error."""
    rng = np.random.default_rng(seed)
    return replace(routing, local_m=routing.local_m + rng.normal(0.0, std_m, routing.local_m.shape))


@cache
def load_description(path: Path = ROBOT_DIR / "robot.yaml") -> CdsmDescription:
    """Parse and check robot.yaml (cached: the file is read once per process)."""
    data = load_validated(path, "cdm_console.model.cdsm.schema:SCHEMA")
    arm = data["arm"]
    lengths = (arm["length_1"], arm["length_2"], arm["length_3"])
    links = tuple(
        # paper (x, y, z) in O_k -> ours (across, out of plane, along)
        Link(mass_kg=lk["mass"], inertia_zz=lk["inertia_yy"], com_distal_m=(lk["com_z"], lk["com_x"], lk["com_y"]))
        for lk in (data["links"][f"link{k}"] for k in (1, 2, 3))
    )
    act = data["actuators"]
    actuator = Actuator(act["lead_per_rad"], act["motor_inertia"], act["screw_inertia"], act["slider_mass"],
                        act["slider_damping"])
    return CdsmDescription(
        arm=ArmGeometry(lengths, elbow_sign=arm["elbow_sign"]),
        links=links,
        off_axis_inertia_ratio=data["off_axis_inertia_ratio"],
        routing=build_routing(data["routing"], lengths),
        actuator=actuator,
        cable_stiffness=data["cables"]["stiffness"],
        cable_damping=data["cables"]["damping"],
        joint_friction=data["joints"]["viscous_friction"],
        sensors=data["sensors"],
        control_period_s=data["rates"]["control_period"],
        plant_step_s=data["rates"]["plant_step"],
        t_min=data["tensions"]["t_min"],
        t_max=data["tensions"]["t_max"],
        tension_alarm_margin=data["tensions"]["alarm_margin"],
        tension_runaway_factor=data["tensions"]["runaway_factor"],
        routing_error_m=data["plant_truth"]["routing_error"],
        routing_error_seed=int(data["plant_truth"]["routing_error_seed"]),
        path=data["path"],
        presets=data["controllers"],
        file=path,
        urdf_path=path.parent / data["urdf"],
    )
