"""The motor zero-offset procedure (paper 000, after eq. 18) as a wizard, repeated until |u| balances.

Steps: prepare -> push toward +theta and hold -> push toward -theta and hold -> compare the two
|u| -> (not balanced: correct the offset of f_bar by `offset_rule`, next round from the first
push) -> save. The procedure starts from a saved f_kin calibration and saves a new one (its
child) with the corrected offset; the parent stays as it was.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from cdm_console.calibration import store
from cdm_console.calibration.fkin_fit import CalibrationError
from cdm_console.calibration.offset_rule import next_offset, nominal_slope
from cdm_console.calibration.params import ZERO_OFFSET_PARAMS
from cdm_console.calibration.procedure import Procedure, Step
from cdm_console.calibration.push import PushResult, PushRun, drive_torque
from cdm_console.calibration.rig import Rig
from cdm_console.calibration.steps import Motion, MotionStep, SaveStep, SavingProcedure
from cdm_console.calibration.table import CalibratedKinematics
from cdm_console.calibration.truth_check import truth_report
from cdm_console.model.lims.cables import ideal_fkin
from cdm_console.params import ParamSet
from cdm_console.sim.lims.simulation import LimsSimulation


class PrepareHold(Step):
    """No load; the controller is about to hold theta_d = 0."""

    key = "prepare"
    title = "Prepare the hold"
    system = "Nothing moves yet."

    def __init__(self, params: ParamSet, base: store.Calibration) -> None:
        self.instruction = (f"Remove every load from the link end. The proposed controller will hold theta_d = 0 "
                            f"with tau_m = {params['hold_tau_m']:g} N·m using calibration {base.id}. Press Next.")


class PushStep(MotionStep):
    """Push one way, hold until static, read |u|."""

    def __init__(self, direction: int) -> None:
        super().__init__()
        self.direction = direction
        toward = "+theta (down)" if direction > 0 else "-theta (up)"
        self.key = "push_positive" if direction > 0 else "push_negative"
        self.title = f"Push toward {toward}"
        self.instruction = (f"Release the link, then push its end toward {toward} until it gives way a few degrees "
                            "and hold it still until the bar completes. (Simulation: the scripted hand pushes.)")
        self.system = ("Holds theta_d = 0 with sigma(tau_R) saturated; waits until the link is static, then reads "
                       "the drive torque |u|.")

    def start(self, procedure: Procedure) -> Motion:
        """A fresh hold run with the current candidate offset."""
        assert isinstance(procedure, ZeroOffsetCalibration)
        procedure.pushes.pop(self.direction, None)
        sim = procedure.hold_run()
        return PushRun(sim, self.direction, procedure.params)

    def finish(self, procedure: Procedure) -> None:
        """Keep the reading and the trace behind it."""
        assert isinstance(procedure, ZeroOffsetCalibration) and isinstance(self.motion, PushRun)
        assert self.motion.result is not None
        procedure.pushes[self.direction] = self.motion.result
        procedure.traces[f"round{procedure.round}.{self.key}"] = self._trace(self.motion.sim)

    @staticmethod
    def _trace(sim: LimsSimulation) -> dict[str, np.ndarray]:
        rows = sim.record()
        return {"t": rows["t"], "theta_deg": np.degrees(rows["measurement.theta"]),
                "u_nm": drive_torque(rows, sim.params)}

    def data(self) -> dict[str, np.ndarray]:
        """theta and u so far."""
        return {} if not isinstance(self.motion, PushRun) else self._trace(self.motion.sim)

    def status(self) -> str:
        """The phase, or the reading."""
        if not isinstance(self.motion, PushRun):
            return ""
        r, recorder = self.motion.result, self.motion.sim.recorder
        if r is None and not recorder.length:
            return self.motion.phase
        if r is None:
            return f"{self.motion.phase}: theta = {math.degrees(recorder.last('measurement.theta')):.2f}°"
        return f"|u| = {r.u_abs_nm:.4f} N·m at theta = {r.theta_deg:.2f}° (sigma = {r.sigma_nm:+.2f} N·m)"


class CompareStep(Step):
    """Compare the two |u|; correct the offset or declare convergence."""

    key = "compare"
    title = "Compare |u|"
    instruction = "Read the comparison. Press Next to correct the offset and push again, or to go on to save."
    system = ("D = |u(sigma=+tau_m)| - |u(sigma=-tau_m)|; converged when |D| <= tolerance, else the offset moves by "
              "a secant step (nominal slope in round 1).")
    operator = False

    def __init__(self) -> None:
        self.summary = ""

    def enter(self, procedure: Procedure) -> None:
        """Work out (without committing) what the two readings say."""
        assert isinstance(procedure, ZeroOffsetCalibration)
        imbalance, converged, offset = procedure.assess()
        rho_mm = 1e3 * procedure.rig.kit.description.rho_m
        verdict = ("balanced: converged" if converged else
                   f"offset {rho_mm * procedure.offset:+.4f} mm -> {rho_mm * offset:+.4f} mm (cable length)")
        self.summary = (f"round {procedure.round}: |u| {procedure.pushes[1].u_abs_nm:.4f} N·m (push +theta) vs "
                        f"{procedure.pushes[-1].u_abs_nm:.4f} N·m (push -theta), D = {imbalance:+.5f} N·m; {verdict}")

    def ready(self, procedure: Procedure) -> bool:
        """Both pushes were read."""
        return isinstance(procedure, ZeroOffsetCalibration) and len(procedure.pushes) == 2

    def fraction(self) -> float:
        """Instantaneous."""
        return 1.0

    def status(self) -> str:
        """The comparison."""
        return self.summary

    def leave(self, procedure: Procedure) -> str | None:
        """Record the round; loop back, go on to save, or fail after the last round."""
        assert isinstance(procedure, ZeroOffsetCalibration)
        entry = procedure.close_round()
        if entry["converged"]:
            return None
        if procedure.round >= procedure.params["max_rounds"]:
            raise CalibrationError(f"|u| did not balance within {procedure.params['max_rounds']} rounds "
                                   f"(last imbalance {entry['imbalance_nm']:+.4f} N·m); nothing was saved")
        procedure.round += 1
        return "push_positive"


class ZeroOffsetCalibration(SavingProcedure):
    """The zero-offset wizard on top of a saved f_kin calibration."""

    name = "zero-offset"

    def __init__(self, rig: Rig, base: str = "latest", params: ParamSet | None = None, *,
                 root: str | Path | None = None) -> None:
        self.rig, self.robot, self.root = rig, rig.kit.name, root
        d = rig.kit.description
        self.ideal = ideal_fkin(d.n_segments, d.d_m, d.rho_m)
        self.base = store.resolve(self.robot, base, root=root)
        self.table = self.base.kinematics(self.ideal)
        self.offset = self.table.offset_rad
        self.round = 1
        self.rounds: list[dict[str, Any]] = []
        self.pushes: dict[int, PushResult] = {}
        self.traces: dict[str, dict[str, np.ndarray]] = {}
        params = params or ParamSet.of(ZERO_OFFSET_PARAMS)
        self.slope = nominal_slope(d.nominal_stiffness_n_per_m, d.rho_m, rig.params()["K1"])
        super().__init__([PrepareHold(params, self.base), PushStep(+1), PushStep(-1), CompareStep(),
                          SaveStep("Release the link, then press Save to store and activate the corrected "
                                   "calibration.")], params)

    @property
    def converged(self) -> bool:
        """Whether the last round balanced."""
        return bool(self.rounds) and self.rounds[-1]["converged"]

    def candidate(self) -> CalibratedKinematics:
        """The table with the offset under test."""
        return self.table.with_offset(self.offset)

    def hold_run(self) -> LimsSimulation:
        """The proposed controller holding theta_d = 0 with the candidate kinematics."""
        return self.rig.hold_run(self.candidate(), f"{self.base.id} (offset under test)", self.params["hold_tau_m"],
                                 duration_s=10.0)

    def imbalance(self) -> float:
        """D = |u| with sigma = +tau_m minus |u| with sigma = -tau_m."""
        by_sign = {np.sign(r.sigma_nm): r.u_abs_nm for r in self.pushes.values()}
        if set(by_sign) != {1.0, -1.0}:
            raise CalibrationError("the two pushes did not saturate sigma(tau_R) in opposite directions")
        return by_sign[1.0] - by_sign[-1.0]

    def assess(self) -> tuple[float, bool, float]:
        """(imbalance D, converged, the offset the rule gives next) for the two pushes of this round."""
        imbalance = self.imbalance()
        converged = abs(imbalance) <= self.params["tolerance_nm"]
        if converged:
            return imbalance, True, self.offset
        offsets = [*(r["offset_rad"] for r in self.rounds), self.offset]
        imbalances = [*(r["imbalance_nm"] for r in self.rounds), imbalance]
        return imbalance, False, next_offset(offsets, imbalances, self.slope)

    def close_round(self) -> dict[str, Any]:
        """Log this round and, unless it balanced, move the offset for the next."""
        imbalance, converged, offset = self.assess()
        rho = self.rig.kit.description.rho_m
        entry = {
            "round": self.round,
            "offset_rad": float(self.offset),
            "offset_mm": round(1e3 * rho * self.offset, 6),
            "u_abs_push_positive_nm": round(self.pushes[1].u_abs_nm, 6),
            "u_abs_push_negative_nm": round(self.pushes[-1].u_abs_nm, 6),
            "theta_push_positive_deg": round(self.pushes[1].theta_deg, 4),
            "theta_push_negative_deg": round(self.pushes[-1].theta_deg, 4),
            "imbalance_nm": float(imbalance),
            "converged": converged,
        }
        self.rounds.append(entry)
        self.offset = offset
        self.pushes = {}
        return entry

    def truth(self) -> dict[str, Any]:
        """Errors against the simulated plant's true f_kin (simulation truth, for the report only)."""
        grid = np.degrees(self.table.grid_rad)
        return truth_report(self.candidate(), self.rig.params(), self.rig.kit.description, float(grid[0]),
                            float(grid[-1]))

    def record(self) -> tuple[dict[str, Any], dict[str, Any]]:
        """A child of the base calibration: same table, corrected offset, the rounds and their traces."""
        rho = self.rig.kit.description.rho_m
        summary = {
            "procedure": "zero-offset",
            "parent": self.base.id,
            "offset_rad": float(self.offset),
            "offset_mm": round(1e3 * rho * self.offset, 6),
            "known_load_kg": self.base.summary.get("known_load_kg"),
            "procedure_params": self.params.as_dict(),
            "rig_overrides": dict(self.rig.overrides),
            "rounds": self.rounds,
            "converged": self.converged,
            "simulation_truth": self.truth(),
        }
        arrays: dict[str, Any] = {name: value for name, value in self.base.arrays().items()
                                  if name.startswith("table.")}
        for key, trace in self.traces.items():
            arrays.update({f"{key}.{name}": value for name, value in trace.items()})
        return summary, arrays
