"""The LIMS elbow kit: its controllers, experiments (from robot.yaml) and how to build a run."""

from __future__ import annotations

from dataclasses import replace
from functools import cached_property
from pathlib import Path
from typing import Any

from cdm_console.control.lims import kinematics, pid, proposed
from cdm_console.control.lims.knowledge import ElbowKnowledge
from cdm_console.control.trajectories import TRAJECTORY_PARAMS
from cdm_console.model.lims.cables import ideal_fkin
from cdm_console.model.lims.description import LimsDescription, load_lims_description
from cdm_console.model.robot_file import RobotFileError
from cdm_console.params import Param, ParamError, ParamSet, require_choice
from cdm_console.plugins import ControllerPlugin, report
from cdm_console.registry import ROBOTS_DIR, controller_plugins
from cdm_console.sim.lims.params import rig_params
from cdm_console.sim.lims.simulation import LimsSimulation, true_fkin

CONTROLLERS = {
    "proposed": (proposed.ProposedController, proposed.PARAMS),
    "pid": (pid.PidController, pid.PARAMS),
    "kinematics": (kinematics.KinematicsController, kinematics.PARAMS),
}

CALIBRATION_MODES = ("none", "oracle", "latest", "<id>")
"""Knowledge modes: the ideal f_kin, the plant's true one, the active or a named saved calibration."""


class LimsKit:
    """Entry point for the CLI and the console (see `cdm_console.registry.RobotKit`)."""

    name = "lims_elbow"
    default_controller = "proposed"
    default_experiment = "exp1"
    #: Metrics of `cdm-console run --experiment all --table` (the paper's, plus bound and slack summaries).
    #: Table III is shown both over the whole run and over the steady window (the experiment's `mae_window_s`).
    table_metrics = ("mae_deg", "mae_deg_window", "max_abs_err_deg", "tau_hat_min_nm", "tau_hat_max_nm",
                     "tau_hat_min_nm_window", "tau_hat_max_nm_window", "tau_exceed_s", "tau_exceed_max_nm",
                     "sigma_saturated_s", "min_tension_n", "min_tension_n_window", "below_f0_s", "q_tilde_max_deg",
                     "stick_peak_force_n", "stick_broken")

    def __init__(self, robot_file: Path | None = None) -> None:
        self.robot_file = robot_file or ROBOTS_DIR / "lims_elbow" / "robot.yaml"

    @property
    def urdf_path(self) -> Path:
        """The URDF its robot file names (beside that file), which the console draws."""
        return self.description.urdf_path

    def with_robot_file(self, robot_file: Path) -> LimsKit:
        """The same kit reading another robot file (validated on first use)."""
        kit = LimsKit(robot_file)
        _ = kit.description
        return kit

    @cached_property
    def description(self) -> LimsDescription:
        """The validated robot file: its schema, then every experiment's runs against the declarations."""
        description = load_lims_description(self.robot_file)
        for name in description.controller_presets:
            if name not in CONTROLLERS:
                raise RobotFileError(f"{self.robot_file}: controllers.{name}: unknown controller; "
                                     f"available: {', '.join(CONTROLLERS)}")
        for name, entry in description.experiments.items():
            for controller in entry.get("controllers") or CONTROLLERS:
                if controller not in CONTROLLERS:
                    raise RobotFileError(f"{self.robot_file}: experiments.{name}.controllers: unknown controller "
                                         f"{controller!r}; available: {', '.join(CONTROLLERS)}")
                self._check_variants(description, name, controller)
            for metric, by_controller in (entry.get("paper") or {}).items():
                for controller in by_controller:
                    if controller not in CONTROLLERS:
                        raise RobotFileError(f"{self.robot_file}: experiments.{name}.paper.{metric}.{controller}: "
                                             f"unknown controller; available: {', '.join(CONTROLLERS)}")
        for name, (_, params) in CONTROLLERS.items():  # the robot file is the only home of a preset value
            if name not in description.controller_presets:
                raise RobotFileError(f"{self.robot_file}: controllers.{name}: missing; expected its preset "
                                     "(source and values)")
            missing = [p for p in params if p.name not in description.controller_presets[name]["values"]]
            if missing:
                raise RobotFileError(f"{self.robot_file}: controllers.{name}.values.{missing[0].name}: missing; "
                                     f"expected a value in {missing[0].range_text()}")
        return description

    def _check_variants(self, description: LimsDescription, experiment: str, controller: str) -> None:
        """Every variant of `experiment` gives `controller` a valid, consistent parameter set."""
        preset = (description.controller_presets.get(controller) or {}).get("values", {})
        declared = self._declare(description, controller, CONTROLLERS[controller][1], preset, experiment)
        names = {p.name for p in declared}
        for index, variant in enumerate(description.experiments[experiment].get("variants") or [{}]):
            unknown = [k for k in variant if k not in names and not self._declared_anywhere(k)]
            if unknown:
                raise RobotFileError(f"{self.robot_file}: experiments.{experiment}.variants[{index}].{unknown[0]}: "
                                     "unknown parameter")
            try:
                ParamSet.of(declared, {k: v for k, v in variant.items() if k in names})
            except ParamError as exc:
                raise RobotFileError(f"{self.robot_file}: experiments.{experiment}.variants[{index}]: {exc}") from None

    @cached_property
    def plugin_controllers(self) -> dict[str, ControllerPlugin]:
        """Plug-in controllers for this robot whose declarations fit it (the others are reported and left out)."""
        accepted = {}
        for name, plugin in controller_plugins(self.name, CONTROLLERS).items():
            try:
                self._check_plugin(plugin)
            except ParamError as exc:
                report(f"plug-in {name!r} (cdm_console.controllers): does not fit {self.name}: {exc}")
            else:
                accepted[name] = plugin
        return accepted

    def _check_plugin(self, plugin: ControllerPlugin) -> None:
        """Its parameters must not re-declare the rig's or the trajectory's, and its presets must be valid."""
        declared = ParamSet.of((*rig_params(self.description), *TRAJECTORY_PARAMS, *plugin.params))  # no twice
        for name, value in plugin.presets.items():
            declared.checked(name, value)

    @property
    def controllers(self) -> tuple[str, ...]:
        """The shipped controllers, then the plug-ins'."""
        return (*CONTROLLERS, *self.plugin_controllers)

    def _controller(self, name: str) -> tuple[Any, tuple[Param, ...], dict[str, Any]]:
        """(factory, declared parameters, preset values) of controller `name`."""
        if name in CONTROLLERS:
            factory, params = CONTROLLERS[name]
            return factory, params, self.description.controller_presets.get(name, {}).get("values", {})
        require_choice("controller", name, self.controllers)
        plugin = self.plugin_controllers[name]
        return plugin.factory, plugin.params, dict(plugin.presets)

    @property
    def title(self) -> str:
        """Display name."""
        return self.description.title

    @property
    def experiments(self) -> tuple[str, ...]:
        """Experiment names from robot.yaml."""
        return tuple(self.description.experiments)

    def experiment(self, name: str) -> dict[str, Any]:
        """The experiment's entry in robot.yaml, or a ValueError listing the known ones."""
        require_choice("experiment", name, self.experiments)
        return self.description.experiments[name]

    def declared_params(self, experiment: str, controller: str) -> list[Param]:
        """Rig, trajectory and controller parameters, defaults from the presets and the experiment."""
        _, params, preset = self._controller(controller)
        require_choice("experiment", experiment, self.experiments)
        return self._declare(self.description, controller, params, preset, experiment)

    def _declare(self, description: LimsDescription, controller: str, params: tuple[Param, ...],
                 preset: dict[str, Any], experiment: str) -> list[Param]:
        """Rig, trajectory and `params`, defaults from `preset`, the experiment's values and its first variant."""
        declared = {p.name: p for p in (*rig_params(description), *TRAJECTORY_PARAMS, *params)}
        entry = description.experiments[experiment]
        variants = entry.get("variants") or [{}]
        layers = (
            (f"controllers.{controller}.values", preset, True),
            (f"experiments.{experiment}.set", entry.get("set", {}), False),
            (f"experiments.{experiment}.variants[0]", variants[0], False),
        )
        for where, values, strict in layers:
            for name, value in values.items():
                if name not in declared:
                    if strict or not self._declared_anywhere(name):
                        raise RobotFileError(f"{self.robot_file}: {where}.{name}: unknown parameter")
                    continue
                try:
                    declared[name] = replace(declared[name], default=declared[name].validate(value))
                except ParamError as exc:
                    raise RobotFileError(f"{self.robot_file}: {where}.{name}: {exc}") from None
        return list(declared.values())

    @staticmethod
    def _declared_anywhere(name: str) -> bool:
        """Experiment values may address parameters of one shipped controller only (e.g. its gains)."""
        return any(name == p.name for _, params in CONTROLLERS.values() for p in params)

    def duration_s(self, experiment: str) -> float:
        """How long the experiment runs."""
        return float(self.experiment(experiment)["duration_s"])

    def knowledge(self, params: ParamSet, calibration: str) -> ElbowKnowledge:
        """What the controller is handed: nominal values and the kinematics of the knowledge mode."""
        d = self.description
        if calibration == "none":
            kin: Any = ideal_fkin(d.n_segments, d.d_m, d.rho_m)
        elif calibration == "oracle":
            kin = true_fkin(params, d)
        else:
            from cdm_console.calibration import store as calibration_store  # scipy: only for saved calibrations

            saved = calibration_store.resolve(self.name, calibration)
            kin = saved.kinematics(ideal_fkin(d.n_segments, d.d_m, d.rho_m))
            calibration = saved.id
        return ElbowKnowledge(
            rho_m=d.rho_m,
            n_segments=d.n_segments,
            d_m=d.d_m,
            h_m=d.h_m,
            stiffness_n_per_m=d.nominal_stiffness_n_per_m,
            drum_inertia_kgm2=d.drum_inertia_kgm2,
            link=d.nominal_link,
            kinematics=kin,
            source=calibration,
        )

    def build(
        self,
        experiment: str,
        controller: str,
        *,
        overrides: dict[str, Any] | None = None,
        calibration: str = "none",
    ) -> LimsSimulation:
        """A run ready to step."""
        params = ParamSet.of(self.declared_params(experiment, controller), overrides)
        factory = self._controller(controller)[0]
        return LimsSimulation(
            self.description, factory, controller, experiment, params,
            self.knowledge(params, calibration), self.duration_s(experiment),
            mae_window_s=tuple(self.experiment(experiment).get("mae_window_s") or ()) or None,
        )

    def variants(self, experiment: str) -> list[dict[str, Any]]:
        """The runs the paper reports for this experiment."""
        return [dict(v) for v in (self.experiment(experiment).get("variants") or [{}])]

    def paper_values(self, experiment: str, controller: str, variant: dict[str, Any]) -> dict[str, Any]:
        """The paper's numbers for this run (metric -> value), where it gives them."""
        index = self.variants(experiment).index(variant) if variant in self.variants(experiment) else None
        result = {}
        for metric, by_controller in (self.experiment(experiment).get("paper") or {}).items():
            values = by_controller.get(controller)
            if values is not None and index is not None and index < len(values) and values[index] is not None:
                result[metric] = values[index]
        return result


KIT = LimsKit()
