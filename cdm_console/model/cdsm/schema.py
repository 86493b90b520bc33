"""The schema of `robots/cdsm_3dof/robot.yaml`: every section, quantity and relation the file may hold.

Validated by `cdm_console.model.robot_schema` (quantities to SI); `description.load_description`
builds the robot from the result.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import Field, model_validator

from cdm_console.model.robot_schema import Claim, ParamValue, Quantity, Section, relation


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
"""What robot.yaml may contain (`load_validated` names it as this module's `SCHEMA`)."""
