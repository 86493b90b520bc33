"""The simulated rig a procedure works on: LIMS elbow runs built for the sweeps and the pushes.

A procedure sees what the console sees of a run — measurements, commands, its own knowledge —
and nothing of the plant. The operator's `--set` values (truth, non-idealities, drive gains)
apply to every run; the procedure itself sets the trajectory, the torque bound and the load.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from cdm_console.calibration.motions import sweep_factory
from cdm_console.control.lims.knowledge import ElbowKnowledge, Kinematics
from cdm_console.control.lims.proposed import ProposedController
from cdm_console.kits.lims_elbow import KIT, LimsKit
from cdm_console.params import ParamError, ParamSet
from cdm_console.sim.lims.simulation import LimsSimulation

#: Experiment and controller whose declarations (rig, trajectory, drive gains) the runs start from.
BASE_EXPERIMENT = "exp1"
BASE_CONTROLLER = "proposed"
#: Run parameters each procedure step sets itself.
PROCEDURE_SET = frozenset({"trajectory", "offset_deg", "tau_m", "load_kg", "drag_amplitude_deg"})


@dataclass
class Rig:
    """How to build the procedure's runs; `overrides` are the operator's validated `--set` values."""

    kit: LimsKit = KIT
    overrides: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name in self.overrides:
            if name in PROCEDURE_SET:
                raise ParamError(f"{name} is set by the procedure itself; it cannot be overridden")
        params = self.params()
        self.overrides = {name: params[name] for name in self.overrides}

    def params(self, **procedure_values: Any) -> ParamSet:
        """The run's parameters: declared defaults, then the overrides, then the procedure's values."""
        params = ParamSet.of(self.kit.declared_params(BASE_EXPERIMENT, BASE_CONTROLLER))
        for name, value in {"drag_amplitude_deg": 0.0, **self.overrides, **procedure_values}.items():
            params.set(name, value)
        return params

    def knowledge(self, params: ParamSet, kinematics: Kinematics | None = None, source: str = "none") -> ElbowKnowledge:
        """What the controller knows: the nominal model, with `kinematics` in place of the ideal one if given."""
        base = self.kit.knowledge(params, "none")
        return base if kinematics is None else replace(base, kinematics=kinematics, source=source)

    def sweep_run(self, start_deg: float, span_rad: float, duration_s: float, load_kg: float) -> LimsSimulation:
        """A slow motion test starting at rest at `start_deg` with `load_kg` hung at the tip."""
        params = self.params(trajectory="hold", offset_deg=start_deg, load_kg=load_kg)
        return LimsSimulation(self.kit.description, sweep_factory(span_rad, duration_s), "motor sweep",
                              "calibration sweep", params, self.knowledge(params), duration_s)

    def hold_run(self, kinematics: Kinematics, source: str, tau_m: float, duration_s: float) -> LimsSimulation:
        """The proposed controller holding theta_d = 0 with bound `tau_m`, using the candidate kinematics."""
        params = self.params(trajectory="hold", offset_deg=0.0, tau_m=tau_m, load_kg=0.0)
        return LimsSimulation(self.kit.description, ProposedController, "proposed", "calibration hold", params,
                              self.knowledge(params, kinematics, source), duration_s)
