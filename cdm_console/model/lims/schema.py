"""The schema of `robots/lims_elbow/robot.yaml`: every section, quantity and relation the file may hold.

Validated by `cdm_console.model.robot_schema` (quantities to SI); `description.load_lims_description`
builds the robot from the result.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field, model_validator

from cdm_console.model.robot_schema import Claim, ParamValue, Quantity, Section, relation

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
"""What robot.yaml may contain (`load_validated` names it as this module's `SCHEMA`)."""
