"""The 3-DOF six-cable CDSM kit (paper 001): the charging experiment with three controllers."""

from __future__ import annotations

from functools import cached_property
from pathlib import Path
from typing import Any

from cdm_console.control.cdsm.params import CONTROLLERS, declared, run_params
from cdm_console.model.cdsm.description import ROBOT_DIR, CdsmDescription, load_description
from cdm_console.model.robot_file import RobotFileError
from cdm_console.params import Param, ParamError, require_choice
from cdm_console.sim.cdsm.simulation import CdsmSimulation

EXPERIMENTS = ("charging",)


class CdsmKit:
    """Entry point for the CLI and the console (see `cdm_console.registry.RobotKit`)."""

    name = "cdsm_3dof"
    title = "3-DOF six-cable serial manipulator (paper 001)"
    controllers = CONTROLLERS
    experiments = EXPERIMENTS
    default_controller = "theorem1"
    default_experiment = "charging"

    def __init__(self, robot_file: Path | None = None) -> None:
        self.robot_file = robot_file or ROBOT_DIR / "robot.yaml"

    @property
    def urdf_path(self) -> Path:
        """The URDF its robot file names (beside that file), which the console draws."""
        return self.description.urdf_path

    def with_robot_file(self, robot_file: Path) -> CdsmKit:
        """The same kit reading another robot file (validated now)."""
        kit = CdsmKit(Path(robot_file))
        _ = kit.description
        return kit

    @cached_property
    def description(self) -> CdsmDescription:
        """The validated robot file; each preset is checked against its controller's declarations."""
        description = load_description(self.robot_file)
        try:
            run_params(description)
        except ParamError as exc:
            raise RobotFileError(f"{self.robot_file}: {exc}") from None
        for controller in CONTROLLERS:
            try:
                names = {p.name for p in declared(description, controller)}
            except ParamError as exc:
                raise RobotFileError(f"{self.robot_file}: controllers.{controller}.values.{exc}") from None
            unknown = sorted(set(description.presets[controller]["values"]) - names)
            if unknown:
                raise RobotFileError(f"{self.robot_file}: controllers.{controller}.values.{unknown[0]}: "
                                     "unknown parameter")
        return description

    def _check(self, experiment: str, controller: str) -> None:
        require_choice("experiment", experiment, EXPERIMENTS)
        require_choice("controller", controller, CONTROLLERS)

    def declared_params(self, experiment: str, controller: str) -> list[Param]:
        """Gains (defaults: Tables 3, 4 and the pole-placement PID), tension bounds, path and plant knobs."""
        self._check(experiment, controller)
        return declared(self.description, controller)

    def build(self, experiment: str, controller: str, *, overrides: dict[str, Any] | None = None,
              calibration: str = "none") -> CdsmSimulation:
        """A charging run ready to step; this robot has no calibration procedure."""
        self._check(experiment, controller)
        if calibration != "none":
            raise ValueError(f"cdsm_3dof has no calibration; got {calibration!r}")
        return CdsmSimulation(controller, overrides, self.description)

    def variants(self, experiment: str) -> list[dict[str, Any]]:
        """One run per controller; the paper varies nothing else."""
        self._check(experiment, self.default_controller)
        return [{}]

    def paper_values(self, experiment: str, controller: str, variant: dict[str, Any]) -> dict[str, Any]:
        """The paper reports this experiment only in figures (Figs. 7-18), so there are no numbers."""
        self._check(experiment, controller)
        return {}


KIT = CdsmKit()
