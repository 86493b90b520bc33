"""What the 3-DOF CDSM is: `robots/cdsm_3dof/robot.yaml` loaded into SI dataclasses.

Every number in the file is {value, unit, source}; the project's robot-file validator refuses unknown
keys, wrong units and non-physical values, and a number without a source is refused here.
The routing recipe of the file is expanded here into the 36 attachment points of `CableRouting`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cache
from pathlib import Path
from typing import Annotated, Any

import numpy as np
from pydantic import Field, model_validator

from cdm_console.model.cdsm.geometry import ArmGeometry
from cdm_console.model.cdsm.regressor import paper_parameters
from cdm_console.model.cdsm.routing import CableRouting
from cdm_console.model.robot_file import Claim, ParamValue, Quantity, Section, load_yaml, relation, validate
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


def _q(dimension: str, *, signed: bool = False, nonnegative: bool = False, maximum: float | None = None) -> Any:
    return Annotated[float, Quantity(dimension, positive=not (signed or nonnegative), nonnegative=nonnegative,
                                     maximum=maximum)]


Length, SignedLength, Angle = _q("length"), _q("length", signed=True), _q("angle", signed=True)
Time = _q("time", maximum=600.0)
Mass, Inertia = _q("mass"), _q("inertia")
Bits = _q("count", maximum=64)
#: Most plant steps per control period.
MAX_PLANT_STEPS_PER_TICK = 1000


class LinkSection(Section):
    """Inertial data of one link (Table 2), in the paper's frame O_k."""

    mass: Mass
    inertia_yy: Inertia
    com_x: SignedLength
    com_y: SignedLength
    com_z: SignedLength


class Links(Section):
    """The three links."""

    link1: LinkSection
    link2: LinkSection
    link3: LinkSection


class Arm(Section):
    """Link lengths and the inverse-kinematics branch."""

    length_1: Length
    length_2: Length
    length_3: Length
    elbow_sign: Annotated[float, Quantity("ratio", positive=False)]

    @model_validator(mode="after")
    def _sign(self) -> Arm:
        if self.elbow_sign not in (1.0, -1.0):
            raise relation("elbow_sign", f"expected 1 or -1, got {self.elbow_sign:g}")
        return self


class Routing(Section):
    """The routing recipe expanded into 36 attachment points (see robot.yaml)."""

    neutral_1: Angle
    neutral_2: Angle
    neutral_3: Angle
    eyelet_depth: Length
    guide_pitch: Length
    arm_link1_j1: Length
    arm_link2_j1: Length
    arm_link2_j2: Length
    arm_link3_j1: Length
    arm_link3_j2: Length
    arm_link3_j3: Length
    capstan_mu: Annotated[float, Quantity("ratio", nonnegative=True, maximum=2.0)]
    capstan_v_sat: Annotated[float, Quantity("speed")]


class Actuators(Section):
    """The ball-screw drives (eqs. 8-9)."""

    lead_per_rad: Annotated[float, Quantity("lead")]
    motor_inertia: Inertia
    screw_inertia: Inertia
    slider_mass: Mass
    slider_damping: Annotated[float, Quantity("lin_damping", nonnegative=True)]


class CablesSection(Section):
    """Lumped input-side cable stiffness and damping."""

    stiffness: Annotated[float, Quantity("stiffness")]
    damping: Annotated[float, Quantity("lin_damping", nonnegative=True)]


class Joints(Section):
    """Joint friction."""

    viscous_friction: Annotated[float, Quantity("rot_damping", nonnegative=True)]


class SensorsSection(Section):
    """Encoder and load-cell resolutions."""

    joint_encoder_bits: Bits
    motor_encoder_bits: Bits
    tension_resolution: Annotated[float, Quantity("force")]


class Rates(Section):
    """Control period and plant step: the step divides the period a whole number of times (bounded)."""

    control_period: Annotated[float, Quantity("time", maximum=1.0)]
    plant_step: Annotated[float, Quantity("time")]

    @model_validator(mode="after")
    def _whole_multiple(self) -> Rates:
        ratio = self.control_period / self.plant_step
        if ratio < 1 - 1e-9 or abs(ratio - round(ratio)) > 1e-6:
            raise relation("plant_step", "expected rates.control_period to be a whole multiple of it")
        if ratio > MAX_PLANT_STEPS_PER_TICK:
            raise relation("plant_step", f"expected at most {MAX_PLANT_STEPS_PER_TICK} plant steps per control period")
        return self


class Tensions(Section):
    """Bounds of the tension distribution, 0 < T_min < T_max."""

    t_min: Annotated[float, Quantity("force")]
    t_max: Annotated[float, Quantity("force")]
    alarm_margin: Annotated[float, Quantity("force", nonnegative=True)] = Field(
        description="a cable this far outside [T_min, T_max] raises an alarm")
    runaway_factor: Annotated[float, Quantity("ratio", maximum=100.0)] = Field(
        description="a cable above runaway_factor x T_max stops the run as diverged")

    @model_validator(mode="after")
    def _ordered(self) -> Tensions:
        if not self.t_min < self.t_max:
            raise relation("t_min", "expected below tensions.t_max (T_min < T_max)")
        if self.runaway_factor <= 1.0:
            raise relation("runaway_factor", f"expected above 1 (a stop above T_max), got {self.runaway_factor:g}")
        return self


class PlantTruth(Section):
    """What only the plant reads: the seeded attachment-point error."""

    routing_error: Annotated[float, Quantity("length", nonnegative=True, maximum=0.1)]
    routing_error_seed: Annotated[float, Quantity("count", nonnegative=True, maximum=2**31 - 1)]


class PathSection(Section):
    """The charging path (Sec. 6.2.1)."""

    radius: Length
    central_angle: Annotated[float, Quantity("angle")]
    phi0: Angle
    phi1: Angle
    centre_x: SignedLength
    centre_y: SignedLength
    arc_duration: Time
    line_length: Length
    line_duration: Time
    initial_error: Annotated[float, Quantity("angle", nonnegative=True)]


class Preset(Section):
    """A controller preset: declared parameter names and values in their declared units."""

    source: str = Field(min_length=1)
    values: dict[str, ParamValue]


class Controllers(Section):
    """The presets of the three controllers."""

    theorem1: Preset
    theorem2: Preset
    pid: Preset


class CdsmFile(Section):
    """`robots/cdsm_3dof/robot.yaml`."""

    name: str = Field(min_length=1)
    title: str = Field(min_length=1)
    urdf: str = Field(min_length=1)
    arm: Arm
    links: Links
    off_axis_inertia_ratio: Annotated[float, Quantity("ratio")]
    routing: Routing
    actuators: Actuators
    cables: CablesSection
    joints: Joints
    sensors: SensorsSection
    rates: Rates
    tensions: Tensions
    plant_truth: PlantTruth
    path: PathSection
    controllers: Controllers
    claims: list[Claim] | None = Field(None, description="the paper's claims and how the simulation checks them")


SCHEMA = CdsmFile
"""What robot.yaml may contain (validated by cdm_console.model.robot_file, quantities to SI)."""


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
    data = validate(load_yaml(path), SCHEMA, path)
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
