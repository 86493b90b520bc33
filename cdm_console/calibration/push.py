"""One push of the zero-offset procedure: the link holds theta_d = 0, a hand pushes it one way, |u| is read.

Phases: settle (the controller holds theta_d = 0), push (the hand's target moves out to the push
angle over the ramp time), hold (until |dtheta| stays below the static rate for the static
window), measure (mean drive torque u over the measuring window, sigma(tau_R) saturated).
The hand is the operator's stand-in; in the console it is scripted, like Experiment 4's, and it
places itself with the rig's geometry (the tip's position at an angle) as a person's hand would.
Nothing the procedure decides comes from the plant: it reads theta, q_m, and its own commands.

u is what the drive applies, u = u_ff - K1 (q - q_d) - K2 (dq - dq_d), evaluated on the PC's
recorded command and motor reading: a measurement, not plant truth.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cdm_console.calibration.fkin_fit import CalibrationError
from cdm_console.params import ParamSet
from cdm_console.sim.lims.simulation import LimsSimulation

SETTLE_S = 0.3
"""Time the controller holds theta_d = 0 before the hand touches the link."""
TIMEOUT_S = 6.0
"""A push that has not come to rest after this long fails."""


@dataclass(frozen=True)
class PushResult:
    """What one push measured."""

    direction: int
    """+1: the link pushed toward +theta (lowered); -1: toward -theta."""
    u_abs_nm: float
    """|mean u| over the measuring window (N·m)."""
    theta_deg: float
    """Where the link stood while |u| was read."""
    sigma_nm: float
    """sigma(tau_R) while |u| was read (saturated at -+tau_m)."""


def drive_torque(rows: dict[str, np.ndarray], params: ParamSet) -> np.ndarray:
    """The drive's u from recorded commands and motor readings (the drive law of `model.lims.drive`)."""
    return (rows["command.u_ff"] - params["K1"] * (rows["measurement.q"] - rows["command.q_d"])
            - params["K2"] * (rows["measurement.dq_m"] - rows["command.dq_d"]))


class PushRun:
    """Advances one push tick by tick; `result` is set once |u| has been read."""

    def __init__(self, sim: LimsSimulation, direction: int, procedure: ParamSet) -> None:
        self.sim, self.direction = sim, direction
        self.push_rad = direction * procedure.si("push_deg")
        self.ramp_s = procedure["push_ramp_s"]
        self.static_rate = procedure.si("static_rate_deg_s")
        self.window = max(1, round(procedure["static_window_s"] / sim.control_dt))
        self.measure = max(1, round(procedure["measure_s"] / sim.control_dt))
        self.phase = "settle"
        self.static_since: int | None = None
        self.measure_from = 0
        self.result: PushResult | None = None

    @property
    def done(self) -> bool:
        """Whether |u| has been read."""
        return self.result is not None

    def fraction(self) -> float:
        """Rough progress of this push (0..1) for the progress bar."""
        if self.done:
            return 1.0
        return min(0.95, self.sim.t / (SETTLE_S + self.ramp_s + 2.0))

    def advance(self, ticks: int) -> None:
        """Run up to `ticks` control ticks."""
        sim = self.sim
        for _ in range(ticks):
            if self.done:
                return
            self._place_hand()
            sim.step()
            if not sim.health.ok:
                raise CalibrationError(f"the hold run stopped: {sim.health.reason}")
            self._update_phase()

    def _place_hand(self) -> None:
        pushing = self.sim.t - SETTLE_S
        if pushing < 0.0:
            return
        reach = min(1.0, pushing / self.ramp_s)
        tip, _ = self.sim.dynamics.tip_kinematics(self.push_rad * reach)
        self.sim.drag(tip)

    def _update_phase(self) -> None:
        sim = self.sim
        t = sim.t
        if t > TIMEOUT_S:
            raise CalibrationError("the link did not come to rest under the push; push more gently (push_ramp_s) "
                                   "or allow a larger static rate")
        if t < SETTLE_S + self.ramp_s:
            self.phase = "settle" if t < SETTLE_S else "push"
            return
        n = sim.recorder.length
        if self.phase == "push":
            self.phase = "hold"
        rate = abs(sim.recorder.last("measurement.dtheta"))
        if rate >= self.static_rate:
            self.static_since = None
            self.phase = "hold"
            return
        if self.static_since is None:
            self.static_since = n
        if self.phase == "hold" and n - self.static_since >= self.window:
            self.phase, self.measure_from = "measure", n
        elif self.phase == "measure" and n - self.measure_from >= self.measure:
            self._read(sim.record(self.measure_from))

    def _read(self, rows: dict[str, np.ndarray]) -> None:
        sim = self.sim
        sigma = rows["command.sigma"]
        tau_m = sim.params["tau_m"]
        if not np.all(np.abs(sigma) >= tau_m * (1.0 - 1e-9)):
            raise CalibrationError(f"sigma(tau_R) was not saturated at +-{tau_m:g} N·m while the link was held: "
                                   "push further (push_deg) or lower the hold bound (hold_tau_m)")
        u = drive_torque(rows, sim.params)
        self.result = PushResult(self.direction, abs(float(np.mean(u))),
                                 math.degrees(float(np.mean(rows["measurement.theta"]))), float(np.mean(sigma)))
