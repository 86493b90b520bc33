"""The schema of `robots/zylon_6dof/robot.yaml`: every section, quantity and relation the file may hold.

Validated by `cdm_console.model.robot_schema` (quantities to SI); `description.load_description`
builds the robot from the result.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from cdm_console.model.robot_schema import Claim, Quantity, Section, relation
from cdm_console.model.zylon.description import MAX_RUN_S, run_length_s

PerModule = Annotated[tuple[float, ...], Quantity("length", per_item=True)]


class InertiaModel(Section):
    """How link inertia is derived (Table 2 gives none)."""

    value: Literal["solid_cylinder"]
    unit: Literal["-"]
    source: str = Field(min_length=1)


class ArmSection(Section):
    """The six modules (Table 2), base to tip: one value per module in each list."""

    module_mass: Annotated[tuple[float, ...], Quantity("mass", per_item=True)]
    module_com: PerModule = Field(description="CoM from the module's joint axis, along the link")
    link_length: PerModule
    pulley_radius: PerModule
    cable_length: PerModule
    joint_limit: Annotated[float, Quantity("angle", maximum=3.1416)]
    gravity: Annotated[float, Quantity("acceleration", maximum=100.0)]
    inertia_model: InertiaModel

    @model_validator(mode="after")
    def _one_per_module(self) -> ArmSection:
        n = len(self.module_mass)
        for key in ("module_com", "link_length", "pulley_radius", "cable_length"):
            if len(getattr(self, key)) != n:
                raise relation(f"{key}.value", f"expected {n} numbers (one per module, as module_mass), "
                                               f"got {len(getattr(self, key))}")
        return self


def _cable_entry(dimension: str) -> Any:
    return Annotated[dict, Quantity(dimension, extra_keys=("uncertainty",))]


class CableSection(Section):
    """Four-element (Burgers) cable model of Table 1 with its uncertainty, and the pretension."""

    k1: _cable_entry("strain_stiffness")
    c2: _cable_entry("strain_damping")
    k3: _cable_entry("strain_stiffness")
    c3: _cable_entry("strain_damping")
    pretension: Annotated[float, Quantity("force")]


class SensorsSection(Section):
    """Resolutions of the sampled sensor model (`sensing: sampled`)."""

    joint_encoder_bits: Annotated[float, Quantity("count", maximum=64)]
    tension_resolution: Annotated[float, Quantity("force")]


class ControllerSection(Section):
    """Default gains, one per joint."""

    kp3: Annotated[tuple[float, ...], Quantity("gain_per_rad", per_item=True)]
    kp4: Annotated[tuple[float, ...], Quantity("lead", per_item=True)]


class ExperimentSection(Section):
    """The random-step run of Section 2.6.2; its whole length is bounded by MAX_RUN_S."""

    hold: Annotated[float, Quantity("time")]
    step_interval: Annotated[float, Quantity("time")]
    last_interval: Annotated[float, Quantity("time")]
    steps: Annotated[float, Quantity("ratio", maximum=1000)]
    step_amplitude: Annotated[float, Quantity("angle")]

    @model_validator(mode="after")
    def _bounded(self) -> ExperimentSection:
        if self.steps != int(self.steps) or self.steps < 2:
            raise relation("steps", f"expected a whole number >= 2, got {self.steps:g}")
        if run_length_s(self.hold, self.step_interval, self.last_interval, int(self.steps)) > MAX_RUN_S:
            raise relation("hold", f"hold + (steps - 2) x step_interval + 2 x last_interval must be at most "
                                   f"{MAX_RUN_S:g} s")
        return self


class ZylonFile(Section):
    """`robots/zylon_6dof/robot.yaml`."""

    name: str = Field(min_length=1)
    title: str = Field(min_length=1)
    arm: ArmSection
    cable: CableSection
    sensors: SensorsSection
    controller: ControllerSection
    experiment: ExperimentSection
    claims: list[Claim] | None = Field(None, description="the paper's claims and how the simulation checks them")

    @model_validator(mode="after")
    def _gains_per_joint(self) -> ZylonFile:
        n = len(self.arm.module_mass)
        for key in ("kp3", "kp4"):
            if len(getattr(self.controller, key)) != n:
                raise relation(f"controller.{key}.value", f"expected {n} numbers (one per joint)")
        return self


SCHEMA = ZylonFile
"""What robot.yaml may contain (`load_validated` names it as this module's `SCHEMA`)."""
