"""The LIMS elbow robot file: its schema and the immutable description loaded from it.

The description keeps three kinds of numbers apart: the mechanism as built (geometry, link,
cables, actuator, sensors, rates), what controllers may know (`nominal`) and what only the
simulated plant may read (`plant_truth`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

from pydantic import Field, model_validator

from cdm_console.model.robot_file import (
    Claim,
    ParamValue,
    Quantity,
    RobotFileError,
    Section,
    load_yaml,
    relation,
    validate,
)

#: Fastest plant (and drive, and joint loop) rate a robot file may ask for.
MAX_PLANT_HZ = 100_000.0

Length = Annotated[float, Quantity("length")]
Mass = Annotated[float, Quantity("mass")]
Inertia = Annotated[float, Quantity("inertia")]
Stiffness = Annotated[float, Quantity("stiffness")]
Force = Annotated[float, Quantity("force")]
Count = Annotated[float, Quantity("count", maximum=1e9)]
Rate = Annotated[float, Quantity("frequency", maximum=MAX_PLANT_HZ)]
Signed = Annotated[float, Quantity("ratio", positive=False)]
SignedLength = Annotated[float, Quantity("length", positive=False)]

#: Longest experiment: the recorder keeps one row per control tick (600 s at 1 kHz: 600,000 rows).
MAX_DURATION_S = 600.0
#: Most plant steps per control tick (the plant rate over the joint-loop rate).
MAX_PLANT_STEPS_PER_TICK = 1000


class Geometry(Section):
    """The rolling elbow (Appendix)."""

    d: Length = Field(description="half the distance between the pulley centres")
    h: Length = Field(description="diameter of the rolling circular part")
    n: Annotated[float, Quantity("ratio", maximum=64)] = Field(description="straight cable segments per pulley pair")
    rho: Length = Field(description="motor drum radius")
    tip_distance: Length = Field(description="end surface to the rolling circle's centre; loads hang here")

    @model_validator(mode="after")
    def _whole_segments(self) -> Geometry:
        if self.n != int(self.n):
            raise relation("n", f"expected a whole number of cable segments, got {self.n:g}")
        return self


class Link(Section):
    """The elbow link as built (mass, CoM distance, inertia about the CoM)."""

    mass: Mass = Field(description="total mass of the elbow link")
    com_distance: Length = Field(description="CoM to the centre of the circular part")
    inertia_com: Inertia = Field(description="inertia about the CoM")


class Cables(Section):
    """Cable stiffness, pretension F_p and the slack limit F_0 (F_0 < F_p)."""

    stiffness: Stiffness = Field(description="cable stiffness k")
    pretension: Force = Field(description="pretension F_p on both cables")
    slack_limit: Force = Field(description="F_0, below which slack is not tolerated (monitored)")

    @model_validator(mode="after")
    def _slack_below_pretension(self) -> Cables:
        if self.slack_limit >= self.pretension:
            raise relation("slack_limit", "expected below cables.pretension (F_0 < F_p)")
        return self


class Actuator(Section):
    """Motor and gear at the drum."""

    drum_inertia: Inertia = Field(description="J_rho, motor and gear at the drum")


class Sensors(Section):
    """Sensor resolutions of the rig."""

    joint_encoder_bits: Annotated[float, Quantity("count", maximum=64)] = Field(description="joint encoder bits")
    tension_resolution: Force = Field(description="tension sensor resolution")
    motor_encoder_counts: Count = Field(description="motor encoder counts per drum turn")


class Rates(Section):
    """Joint loop, drive and plant rates: plant >= drive >= joint loop, each a whole multiple of the loop."""

    joint_loop: Rate = Field(description="joint (control) loop rate")
    drive: Rate = Field(description="drive rate")
    plant: Rate = Field(description="plant integration rate")

    @model_validator(mode="after")
    def _ordered_multiples(self) -> Rates:
        if not self.plant >= self.drive >= self.joint_loop:
            raise relation("plant", "expected plant >= drive >= joint_loop")
        for key in ("drive", "plant"):
            ratio = getattr(self, key) / self.joint_loop
            if abs(ratio - round(ratio)) > 1e-9:
                raise relation(key, "expected a whole multiple of rates.joint_loop")
        if self.plant / self.joint_loop > MAX_PLANT_STEPS_PER_TICK:
            raise relation("plant", f"expected at most {MAX_PLANT_STEPS_PER_TICK} plant steps per joint-loop tick")
        return self


class Nominal(Section):
    """What controllers may know."""

    inertia_com: Inertia = Field(description="nominal J_c")
    com_distance: Length = Field(description="nominal e")
    mass: Mass = Field(description="nominal m")
    stiffness: Stiffness = Field(description="k used in the feed-forward of eq. 11")


class PlantTruth(Section):
    """What only the simulated plant may read."""

    damping: Annotated[float, Quantity("rot_damping", nonnegative=True)] = Field(description="joint damping B_0")
    true_fkin_scale: Signed = Field(description="true f_kin = ideal x (1 + scale)")
    true_fkin_offset: SignedLength = Field(description="constant cable-length offset")
    true_fkin_ripple: SignedLength = Field(description="amplitude of a 3-theta ripple in cable length")
    motor_offset: Annotated[float, Quantity("angle", positive=False)] = Field(
        description="raw motor encoder reading at the true zero")


class Preset(Section):
    """A controller preset: declared parameter names and values in their declared units."""

    source: str = Field(min_length=1, description="where the values come from")
    values: dict[str, ParamValue] = Field(description="parameter name -> value (checked against the declarations)")


class Experiment(Section):
    """One experiment of the paper as data."""

    title: str = Field(min_length=1, description="shown in the console and the tables")
    source: str = Field(min_length=1, description="where the paper describes it")
    duration_s: float = Field(gt=0, le=MAX_DURATION_S, description="simulated time, s")
    mae_window_s: list[float] | None = Field(None, min_length=2, max_length=2,
                                             description="[start, end] of the windowed MAE, s")
    controllers: list[str] | None = Field(None, min_length=1, description="controllers compared (default: all)")
    set: dict[str, ParamValue] = Field(default_factory=dict, description="parameter values of every variant")
    variants: list[dict[str, ParamValue]] = Field(default_factory=lambda: [{}], min_length=1, max_length=50,
                                                  description="the runs the paper reports")
    paper: dict[str, dict[str, list[float | None]]] = Field(
        default_factory=dict, description="metric -> controller -> the paper's value per variant")

    @model_validator(mode="after")
    def _consistent(self) -> Experiment:
        if self.mae_window_s is not None:
            start, end = self.mae_window_s
            if not 0 <= start < end <= self.duration_s:
                raise relation("mae_window_s", "expected 0 <= start < end <= duration_s")
        for metric, by_controller in self.paper.items():
            for controller, values in by_controller.items():
                if len(values) != len(self.variants):
                    raise relation(f"paper.{metric}.{controller}",
                                   f"expected one value per variant ({len(self.variants)}), got {len(values)}")
        return self


class LimsFile(Section):
    """`robots/lims_elbow/robot.yaml`."""

    name: str = Field(min_length=1, description="robot name")
    title: str = Field(min_length=1, description="display name")
    urdf: str = Field(min_length=1, description="URDF file, relative to the robot file")
    geometry: Geometry
    link: Link
    cables: Cables
    actuator: Actuator
    sensors: Sensors
    rates: Rates
    nominal: Nominal
    plant_truth: PlantTruth
    controllers: dict[str, Preset] = Field(description="presets by controller name")
    experiments: dict[str, Experiment] = Field(min_length=1, description="experiments by name")
    claims: list[Claim] | None = Field(None, description="the paper's claims and how the simulation checks them")


SCHEMA = LimsFile
"""What robot.yaml may contain (validated by cdm_console.model.robot_file, quantities to SI)."""


@dataclass(frozen=True)
class LinkInertia:
    """Mass, CoM distance from the rolling circle's centre, and inertia about the CoM (SI)."""

    mass_kg: float
    com_distance_m: float
    inertia_com_kgm2: float


@dataclass(frozen=True)
class LimsDescription:
    """Everything the robot file says about the LIMS elbow, in SI units."""

    path: Path
    urdf_path: Path
    title: str
    d_m: float
    h_m: float
    n_segments: int
    rho_m: float
    tip_distance_m: float
    link: LinkInertia
    stiffness_n_per_m: float
    pretension_n: float
    slack_limit_n: float
    drum_inertia_kgm2: float
    joint_encoder_bits: int
    tension_resolution_n: float
    motor_encoder_counts: int
    joint_loop_hz: float
    drive_hz: float
    plant_hz: float
    nominal_link: LinkInertia
    nominal_stiffness_n_per_m: float
    truth: dict[str, float]
    """Plant-only truth (SI): damping, true_fkin_scale/offset/ripple, motor_offset."""
    controller_presets: dict[str, dict[str, Any]]
    experiments: dict[str, dict[str, Any]]


def load_lims_description(path: Path) -> LimsDescription:
    """Load and validate a LIMS elbow robot file."""
    raw = validate(load_yaml(path), SCHEMA, path)
    geometry, sensors, rates = raw["geometry"], raw["sensors"], raw["rates"]
    urdf_path = path.parent / raw["urdf"]
    if not urdf_path.is_file():
        raise RobotFileError(f"{path}: urdf: file {urdf_path} not found")
    nominal = raw["nominal"]
    return LimsDescription(
        path=path,
        urdf_path=urdf_path,
        title=raw["title"],
        d_m=geometry["d"],
        h_m=geometry["h"],
        n_segments=int(geometry["n"]),
        rho_m=geometry["rho"],
        tip_distance_m=geometry["tip_distance"],
        link=LinkInertia(raw["link"]["mass"], raw["link"]["com_distance"], raw["link"]["inertia_com"]),
        stiffness_n_per_m=raw["cables"]["stiffness"],
        pretension_n=raw["cables"]["pretension"],
        slack_limit_n=raw["cables"]["slack_limit"],
        drum_inertia_kgm2=raw["actuator"]["drum_inertia"],
        joint_encoder_bits=int(sensors["joint_encoder_bits"]),
        tension_resolution_n=sensors["tension_resolution"],
        motor_encoder_counts=int(sensors["motor_encoder_counts"]),
        joint_loop_hz=rates["joint_loop"],
        drive_hz=rates["drive"],
        plant_hz=rates["plant"],
        nominal_link=LinkInertia(nominal["mass"], nominal["com_distance"], nominal["inertia_com"]),
        nominal_stiffness_n_per_m=nominal["stiffness"],
        truth=dict(raw["plant_truth"]),
        controller_presets=raw["controllers"],
        experiments=raw["experiments"],
    )
