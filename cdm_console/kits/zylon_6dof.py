"""The Zylon-cable hyper-redundant arm kit (paper 003): one controller, the paper's random-step run."""

from __future__ import annotations

from functools import cached_property
from pathlib import Path
from typing import Any

from cdm_console.model.robot_file import RobotFileError
from cdm_console.model.zylon.description import ROBOT_DIR, ZylonDescription, load_description, run_length_s
from cdm_console.params import Param, ParamError, ParamSet, require_choice
from cdm_console.sim.zylon.parameters import declared_params
from cdm_console.sim.zylon.simulation import ZylonSimulation

CONTROLLERS = ("full_state",)
EXPERIMENTS = ("random_steps",)
CALIBRATIONS = ("none",)


class ZylonKit:
    """Entry point for the CLI and the console (see `cdm_console.registry.RobotKit`)."""

    name = "zylon_6dof"
    controllers = CONTROLLERS
    experiments = EXPERIMENTS
    default_controller = "full_state"
    default_experiment = "random_steps"

    def __init__(self, robot_file: Path | None = None) -> None:
        self.robot_file = robot_file or ROBOT_DIR / "robot.yaml"

    def with_robot_file(self, robot_file: Path) -> ZylonKit:
        """The same kit reading another robot file (validated now)."""
        kit = ZylonKit(Path(robot_file))
        try:
            kit.declared_params(kit.default_experiment, kit.default_controller)
        except ParamError as exc:
            raise RobotFileError(f"{robot_file}: {exc}") from None
        return kit

    @cached_property
    def description(self) -> ZylonDescription:
        """The validated robot.yaml."""
        return load_description(self.robot_file)

    @property
    def title(self) -> str:
        """Display name."""
        return "6-DOF Zylon-cable hyper-redundant arm (paper 003)"

    def _check(self, experiment: str, controller: str) -> None:
        require_choice("experiment", experiment, EXPERIMENTS)
        require_choice("controller", controller, CONTROLLERS)

    def experiment(self, name: str) -> dict[str, Any]:
        """The experiment's entry, in the shape the tables expect (title and controllers)."""
        self._check(name, self.default_controller)
        d = self.description
        length = run_length_s(d.hold_s, d.step_interval_s, d.last_interval_s, d.steps)
        return {"title": f"Section 2.6.2: random steps, {length:g} s, K_p3 and K_p4 as Section 4.2. "
                         "Assumed as in the paper's simulation: "
                         "plant = controller's model (Table 1's mean cables) and the exact full state read in "
                         "continuous time; the variants draw the cables within Table 1 or sample the sensors",
                "controllers": list(CONTROLLERS)}

    def declared_params(self, experiment: str, controller: str) -> list[Param]:
        """Gains, experiment, plant-truth and integration parameters, defaults from robot.yaml."""
        self._check(experiment, controller)
        return declared_params(self.description)

    def build(
        self,
        experiment: str,
        controller: str,
        *,
        overrides: dict[str, Any] | None = None,
        calibration: str = "none",
    ) -> ZylonSimulation:
        """A run ready to step; `overrides` are validated against the declarations."""
        if calibration not in CALIBRATIONS:
            raise ValueError(f"unknown calibration {calibration!r}; available: {', '.join(CALIBRATIONS)}")
        params = ParamSet.of(self.declared_params(experiment, controller), overrides)
        return ZylonSimulation(self.description, params, calibration)

    def variants(self, experiment: str) -> list[dict[str, Any]]:
        """The paper's case (plant = model, exact continuous sensing), then the two documented departures."""
        self._check(experiment, self.default_controller)
        return [{}, {"cable_draw": True}, {"sensing": "sampled"}]

    def paper_values(self, experiment: str, controller: str, variant: dict[str, Any]) -> dict[str, Any]:
        """The paper reports no numbers for this run (only Figs. 5-8), so there is nothing to compare."""
        self._check(experiment, controller)
        return {}


KIT = ZylonKit()
