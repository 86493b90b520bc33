"""The planar arm's kit: what the console and the CLI see (one controller, the experiments of robot.yaml)."""

from __future__ import annotations

from dataclasses import replace
from functools import cached_property
from pathlib import Path
from typing import Any

from cdm_console.api import Param, ParamError, ParamSet, RobotFileError
from cdm_planar_arm.controller import GravityPdController, controller_params
from cdm_planar_arm.description import PlanarArmDescription, load_description
from cdm_planar_arm.simulation import PlanarArmSimulation


def _require(what: str, name: str, available: tuple[str, ...]) -> None:
    if name not in available:
        raise ValueError(f"unknown {what} {name!r}; available: {', '.join(available)}")


class PlanarArmKit:
    """Implements `cdm_console.api.RobotKit` for the planar arm."""

    name = "planar_arm"
    controllers = (GravityPdController.name,)
    default_controller = GravityPdController.name
    default_experiment = "reach"

    @cached_property
    def description(self) -> PlanarArmDescription:
        """The checked robot.yaml."""
        return load_description()

    @property
    def title(self) -> str:
        """Display name."""
        return self.description.title

    @property
    def robot_file(self) -> Path:
        """Its robot.yaml (where `cdm-console claims` reads the claims)."""
        return self.description.path

    @property
    def urdf_path(self) -> Path:
        """The URDF the console draws."""
        return self.description.urdf_path

    @property
    def experiments(self) -> tuple[str, ...]:
        """Experiment names from robot.yaml."""
        return tuple(self.description.experiments)

    def experiment(self, name: str) -> dict[str, Any]:
        """The experiment's entry (title, compared controllers)."""
        _require("experiment", name, self.experiments)
        return {**self.description.experiments[name], "controllers": list(self.controllers)}

    def declared_params(self, experiment: str, controller: str) -> list[Param]:
        """Gains, the move, the load, plant truth and the drag spring; defaults from robot.yaml."""
        _require("controller", controller, self.controllers)
        d, entry = self.description, self.experiment(experiment)
        target = entry["target_deg"]
        declared = [
            *controller_params(d),
            Param("target1_deg", float(target[0]), "deg", -90.0, 90.0, 0.5, "Shoulder target", group="trajectory"),
            Param("target2_deg", float(target[1]), "deg", -120.0, 120.0, 0.5, "Elbow target", group="trajectory"),
            Param("move_time_s", float(entry["move_time_s"]), "s", 0.1, 20.0, 0.1, "Duration of the cosine move",
                  group="trajectory"),
            Param("load_kg", 0.0, "kg", 0.0, 1.0, 0.05, "Mass hanging at the tip (truth)", group="load"),
            Param("k_true", d.truth["cable_stiffness_n_per_m"] / 1e3, "N/mm", 1.0, 100.0, 0.5,
                  "True stiffness of each cable", group="plant truth"),
            Param("joint_damping", d.truth["joint_damping_nms"], "N·m·s/rad", 0.0, 1.0, 0.005,
                  "True viscous friction of each joint", group="plant truth"),
            Param("drag_stiffness", 200.0, "N/m", 0.0, 2000.0, 10.0, "Spring of the console's drag handle",
                  group="disturbance"),
        ]
        first = (entry.get("variants") or [{}])[0]
        for i, p in enumerate(declared):
            if p.name in first:
                try:
                    declared[i] = replace(p, default=p.validate(first[p.name]))
                except ParamError as exc:
                    raise RobotFileError(f"{d.path}: experiments.{experiment}.variants[0].{p.name}: {exc}") from None
        return declared

    def build(self, experiment: str, controller: str, *, overrides: dict[str, Any] | None = None,
              calibration: str = "none") -> PlanarArmSimulation:
        """A run ready to step; this robot has no calibration."""
        if calibration != "none":
            raise ValueError(f"planar_arm has no calibration; got {calibration!r}")
        params = ParamSet.of(self.declared_params(experiment, controller), overrides)
        return PlanarArmSimulation(self.description, experiment, params)

    def variants(self, experiment: str) -> list[dict[str, Any]]:
        """The loads robot.yaml lists for the experiment."""
        return [dict(v) for v in (self.experiment(experiment).get("variants") or [{}])]

    def paper_values(self, experiment: str, controller: str, variant: dict[str, Any]) -> dict[str, Any]:
        """No paper: nothing to compare with."""
        return {}


KIT = PlanarArmKit()
