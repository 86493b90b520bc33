"""The f_kin calibration (paper 000, Sec. III-C) as a wizard: two slow motion tests, then the fit.

Steps: prepare (no load) -> slow motion test 1 -> hang the known load and enter its mass ->
slow motion test 2 -> fit (eta_1, eta_2, d_q tau, g_bar, eta_0, f_bar) -> remove the load, save.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from cdm_console.calibration.fkin_fit import CalibrationError, FkinFit, Sweep, eta_on_grid, fit_fkin, theta_grid
from cdm_console.calibration.params import FKIN_PARAMS
from cdm_console.calibration.procedure import Procedure, Step
from cdm_console.calibration.rig import Rig
from cdm_console.calibration.steps import Motion, MotionStep, SaveStep, SavingProcedure
from cdm_console.calibration.table import CalibratedKinematics
from cdm_console.calibration.truth_check import truth_report
from cdm_console.model.lims.cables import ideal_fkin
from cdm_console.params import ParamSet
from cdm_console.sim.lims.simulation import LimsSimulation

SETTLE_S = 0.2
"""Recording continues this long after the ramp ends."""


class SweepRun:
    """One slow motion test in progress."""

    def __init__(self, sim: LimsSimulation, ramp_s: float) -> None:
        self.sim, self.ramp_s = sim, ramp_s
        self.done = False

    def advance(self, ticks: int) -> None:
        """Run up to `ticks` ticks of the test."""
        for _ in range(ticks):
            if self.sim.t >= self.ramp_s + SETTLE_S - 1e-9:
                self.done = True
                return
            self.sim.step()
            if not self.sim.health.ok:
                raise CalibrationError(f"the slow motion test stopped: {self.sim.health.reason}")

    def fraction(self) -> float:
        """Sim time elapsed over the test's length."""
        return min(1.0, self.sim.t / (self.ramp_s + SETTLE_S))

    def sweep(self) -> Sweep:
        """What the encoders recorded."""
        rows = self.sim.record()
        return Sweep(rows["t"], rows["measurement.theta"], rows["measurement.q_m"])


class PrepareStep(Step):
    """Nothing hung on the link, its path clear."""

    key = "prepare"
    title = "Prepare the rig"
    system = "Nothing moves yet."

    def __init__(self, params: ParamSet) -> None:
        low, high = _sweep_ends_deg(params)
        self.instruction = (f"Remove every load from the link end and clear its path from {low:g}° to {high:g}°. "
                            "Press Next when done.")


class LoadStep(Step):
    """The operator hangs the known load and enters its mass."""

    key = "attach_load"
    title = "Hang the known load"
    system = "In simulation, the entered mass is hung on the simulated link for test 2."
    inputs = ("known_load_kg",)

    def __init__(self, tip_distance_m: float) -> None:
        self.instruction = (f"Hang the known load at the link end ({1e3 * tip_distance_m:g} mm from the rolling "
                            "circle's centre) and enter its mass. Press Next when it hangs still.")


class SweepStep(MotionStep):
    """A slow motion test: the motor ramps slowly, (q_m, theta) is recorded."""

    def __init__(self, loaded: bool, params: ParamSet) -> None:
        super().__init__()
        self.loaded = loaded
        self.key = "sweep_loaded" if loaded else "sweep_unloaded"
        self.title = "Slow motion test 2 (known load)" if loaded else "Slow motion test 1 (no load)"
        low, high = _sweep_ends_deg(params)
        self.instruction = "Keep clear of the link while the motor turns slowly; do not touch it."
        self.system = (f"Ramps the motor slowly from where it stands so that the link sweeps {low:g}° -> {high:g}° "
                       f"in about {params['sweep_time_s']:g} s, recording (q_m, theta) at 1 kHz; then checks "
                       "that theta increased strictly with q_m.")
        self.result: Sweep | None = None

    def start(self, procedure: Procedure) -> Motion:
        """Build the test's run at rest at the sweep's start."""
        assert isinstance(procedure, FkinCalibration)
        p = procedure.params
        low, high = _sweep_ends_deg(p)
        ideal = procedure.ideal
        span = ideal.fkin(math.radians(high)) - ideal.fkin(math.radians(low))
        load = p["known_load_kg"] if self.loaded else 0.0
        self.result = None
        return SweepRun(procedure.rig.sweep_run(low, span, p["sweep_time_s"], load), p["sweep_time_s"])

    def finish(self, procedure: Procedure) -> None:
        """Keep the data once theta is shown to increase strictly with q_m over the range."""
        assert isinstance(self.motion, SweepRun) and isinstance(procedure, FkinCalibration)
        sweep = self.motion.sweep()
        eta_on_grid(sweep, procedure.grid(), self.title)
        self.result = sweep
        procedure.sweeps[self.key] = sweep

    def ready(self, procedure: Procedure) -> bool:
        """Done and checked."""
        return self.result is not None

    def data(self) -> dict[str, np.ndarray]:
        """theta (deg) against the raw motor position, as recorded so far."""
        if not isinstance(self.motion, SweepRun):
            return {}
        rows = self.motion.sim.record()
        return {"t": rows["t"], "theta_deg": np.degrees(rows["measurement.theta"]), "q_m_rad": rows["measurement.q_m"]}

    def status(self) -> str:
        """Where the link is."""
        if self.result is not None:
            return f"recorded {self.result.t.size} samples; theta increases strictly with q_m"
        if isinstance(self.motion, SweepRun) and self.motion.sim.recorder.length:
            return f"theta = {math.degrees(self.motion.sim.recorder.last('measurement.theta')):.1f}°"
        return ""


class FitStep(Step):
    """Compute f_bar from the two tests."""

    key = "fit"
    title = "Fit f_kin"
    instruction = "Check the fitted curve against the ideal kinematics, then press Next."
    system = ("eta_1, eta_2 by interpolation; d_q tau from the known load's torque; g_bar from the nominal link; "
              "eta_0 = eta_1 - g_bar / d_q tau; f_bar = eta_0 - eta_0(0), smoothed.")
    operator = False

    def enter(self, procedure: Procedure) -> None:
        """Fit at once (pure computation)."""
        assert isinstance(procedure, FkinCalibration)
        procedure.fit = None
        procedure.fit = procedure.compute_fit()

    def ready(self, procedure: Procedure) -> bool:
        """Ready once the fit exists."""
        return isinstance(procedure, FkinCalibration) and procedure.fit is not None

    def fraction(self) -> float:
        """Instantaneous."""
        return 1.0


class FkinCalibration(SavingProcedure):
    """The f_kin calibration wizard."""

    name = "fkin"

    def __init__(self, rig: Rig, params: ParamSet | None = None, *, root: str | Path | None = None) -> None:
        self.rig, self.robot, self.root = rig, rig.kit.name, root
        d = rig.kit.description
        self.ideal = ideal_fkin(d.n_segments, d.d_m, d.rho_m)
        self.sweeps: dict[str, Sweep] = {}
        self.fit: FkinFit | None = None
        params = params or ParamSet.of(FKIN_PARAMS)
        super().__init__([
            PrepareStep(params), SweepStep(False, params), LoadStep(d.tip_distance_m), SweepStep(True, params),
            FitStep(),
            SaveStep("Remove the known load from the link end, then press Save to store and activate the "
                     "calibration."),
        ], params)

    def grid(self) -> np.ndarray:
        """The table's joint angles."""
        p = self.params
        return theta_grid(p["range_low_deg"], p["range_high_deg"], p["grid_step_deg"])

    def compute_fit(self) -> FkinFit:
        """The fit from both recorded tests."""
        kit = self.rig.kit
        knowledge = self.rig.knowledge(self.rig.params())
        return fit_fkin(self.sweeps["sweep_unloaded"], self.sweeps["sweep_loaded"], self.params["known_load_kg"],
                        knowledge, kit.description.tip_distance_m, self.grid(), self.params["smoothing_deg"],
                        self.ideal.fkin)

    def kinematics(self) -> CalibratedKinematics:
        """The fitted kinematics (zero offset 0 until the zero-offset procedure corrects it)."""
        assert self.fit is not None
        return CalibratedKinematics(self.fit.grid, self.fit.fbar, 0.0, self.ideal)

    def truth(self) -> dict[str, Any]:
        """Errors against the simulated plant's true f_kin (simulation truth, for the report only)."""
        p = self.params
        return truth_report(self.kinematics(), self.rig.params(), self.rig.kit.description,
                            p["range_low_deg"], p["range_high_deg"])

    def record(self) -> tuple[dict[str, Any], dict[str, Any]]:
        """The summary and every step's data."""
        fit = self.fit
        assert fit is not None
        summary = {
            "procedure": "fkin",
            "parent": None,
            "offset_rad": 0.0,
            "offset_mm": 0.0,
            "known_load_kg": self.params["known_load_kg"],
            "procedure_params": self.params.as_dict(),
            "rig_overrides": dict(self.rig.overrides),
            "dq_tau_range_nm_per_rad": [round(float(fit.dq_tau.min()), 4), round(float(fit.dq_tau.max()), 4)],
            "simulation_truth": self.truth(),
        }
        arrays: dict[str, Any] = {"table.theta_rad": fit.grid, "table.fbar_rad": fit.fbar}
        for name in ("eta1", "eta2", "load_torque", "dq_tau", "g_bar", "eta0", "fbar_raw"):
            arrays[f"fit.{name}"] = getattr(fit, name)
        for key, sweep in self.sweeps.items():
            arrays.update({f"{key}.t": sweep.t, f"{key}.theta": sweep.theta, f"{key}.q_m": sweep.q_m})
        return summary, arrays


def _sweep_ends_deg(params: ParamSet) -> tuple[float, float]:
    margin = params["sweep_margin_deg"]
    return params["range_low_deg"] - margin, params["range_high_deg"] + margin
