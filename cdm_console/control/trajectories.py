"""Joint reference trajectories theta_d(t) with their first two derivatives, parameters declared.

Types: cosine ramp (Exp 1, Exp 5), sine (Exp 2), steps (Exp 3), hold (Exp 4), and custom
waypoints joined by a clamped cubic spline. Angles are declared in degrees, returned in rad.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from cdm_console.jit import register_jitable
from cdm_console.params import Param, ParamError, ParamSet, Relation

TRAJECTORY_TYPES = ("cosine_ramp", "sine", "steps", "hold", "waypoints")
#: The types `analytic_reference` evaluates, by their index there (waypoints need the spline).
ANALYTIC_TYPES = TRAJECTORY_TYPES[:4]


def parse_waypoints(text: str) -> tuple[np.ndarray, np.ndarray]:
    """'t:deg, t:deg, ...' -> (times s, angles rad); times must start at 0 and increase."""
    times, angles = [], []
    for item in filter(None, (part.strip() for part in text.split(","))):
        t_text, sep, angle_text = item.partition(":")
        try:
            if not sep:
                raise ValueError
            times.append(float(t_text))
            angles.append(math.radians(float(angle_text)))
        except ValueError:
            raise ParamError(f"waypoints: {item!r} is not 'time_s:angle_deg'") from None
    if len(times) < 2 or times[0] != 0.0 or any(b <= a for a, b in itertools.pairwise(times)):
        raise ParamError("waypoints: expected at least two 'time_s:angle_deg' pairs, starting at 0 s, times increasing")
    if any(abs(a) > math.radians(90.0) for a in angles):
        raise ParamError("waypoints: angles must lie within [-90, 90] deg")
    return np.array(times), np.array(angles)


def _check_waypoints(text: str) -> None:
    parse_waypoints(text)


#: The reference stays within this angle of zero (the range of `offset_deg`).
REACH_LIMIT_DEG = 80.0


def reference_reach_deg(kind: str, offset: float, amplitude: float, step: float, n_steps: int) -> float:
    """Largest |theta_d| (deg) a cosine ramp, sine or step reference reaches (hold and waypoints: the offset)."""
    if kind == "cosine_ramp":
        return max(abs(offset), abs(offset + 2.0 * amplitude))
    if kind == "sine":
        return abs(offset) + abs(amplitude)
    if kind == "steps":
        return max(abs(offset), abs(offset + n_steps * step))
    return abs(offset)


REACH = Relation(("trajectory", "offset_deg", "amplitude_deg", "step_deg", "n_steps"),
                 lambda *values: reference_reach_deg(*values) <= REACH_LIMIT_DEG,
                 f"the reference within ±{REACH_LIMIT_DEG:g} deg (cosine ramp: offset + 2 amplitude; "
                 "sine: |offset| + |amplitude|; steps: offset + n_steps step)")

#: Generic defaults: each experiment of a robot file sets the shape and numbers it needs (the paper's live there).
TRAJECTORY_PARAMS: tuple[Param, ...] = (
    Param("trajectory", "cosine_ramp", choices=TRAJECTORY_TYPES, group="trajectory",
          description="Reference type", relations=(REACH,)),
    Param("offset_deg", 0.0, "deg", -80.0, 80.0, 0.5, "Angle at t = 0 (cosine ramp, sine, steps, hold)",
          group="trajectory"),
    Param("amplitude_deg", 10.0, "deg", -45.0, 45.0, 0.5,
          "Cosine ramp: theta_d = offset + amplitude (1 - cos(pi t / T)); sine: offset + amplitude sin(omega t)",
          group="trajectory"),
    Param("ramp_time_s", 10.0, "s", 0.5, 120.0, 0.5, "Cosine ramp half-period T", group="trajectory"),
    Param("omega", 1.0, "rad/s", 0.1, 40.0, 0.1, "Sine angular frequency", group="trajectory"),
    Param("step_deg", 1.0, "deg", -10.0, 10.0, 0.5, "Step height", group="trajectory"),
    Param("step_period_s", 2.0, "s", 0.1, 20.0, 0.1, "Time between steps", group="trajectory"),
    Param("n_steps", 2, "", 1, 20, 1, "Steps up, then the same number down", group="trajectory", integer=True),
    Param("waypoints", "0:0, 2:10, 4:-5, 6:0", group="trajectory", validator=_check_waypoints,
          description="Custom waypoints 'time_s:angle_deg, ...' joined by a clamped cubic spline"),
)


@register_jitable
def analytic_reference(kind: int, offset: float, amplitude: float, ramp_time: float, omega: float, step: float,
                       step_period: float, n_steps: int, t: float) -> tuple[float, float, float]:
    """(theta_d, dtheta_d, ddtheta_d) at t of the analytic type ANALYTIC_TYPES[kind] (angles in rad)."""
    if kind == 0:
        w = math.pi / ramp_time
        a = amplitude
        return offset + a * (1.0 - math.cos(w * t)), a * w * math.sin(w * t), a * w * w * math.cos(w * t)
    if kind == 1:
        w, a = omega, amplitude
        return offset + a * math.sin(w * t), a * w * math.cos(w * t), -a * w * w * math.sin(w * t)
    if kind == 2:
        k = int(t // step_period)
        level = k if k <= n_steps else max(0, 2 * n_steps - k)
        return offset + level * step, 0.0, 0.0
    return offset, 0.0, 0.0


@dataclass(frozen=True)
class Reference:
    """theta_d and its first two derivatives (rad, rad/s, rad/s²)."""

    theta: float
    dtheta: float
    ddtheta: float


class Trajectory:
    """Evaluates theta_d(t) for the type and parameters of a `ParamSet` holding TRAJECTORY_PARAMS."""

    def __init__(self, params: ParamSet) -> None:
        self.kind = params["trajectory"]
        self.offset = math.radians(params["offset_deg"])
        self.amplitude = math.radians(params["amplitude_deg"])
        self.ramp_time = params["ramp_time_s"]
        self.omega = params["omega"]
        self.step = math.radians(params["step_deg"])
        self.step_period = params["step_period_s"]
        self.n_steps = params["n_steps"]
        self.spline = None
        self._analytic = self.analytic
        if self.kind == "waypoints":
            from scipy.interpolate import CubicSpline  # scipy loads in ~1 s: only when waypoints are used

            times, angles = parse_waypoints(params["waypoints"])
            self.spline = CubicSpline(times, angles, bc_type="clamped")
            self.spline_end = float(times[-1])

    @property
    def analytic(self) -> tuple[int, float, float, float, float, float, float, int] | None:
        """The leading arguments of `analytic_reference` for this trajectory (None for waypoints)."""
        if self.kind not in ANALYTIC_TYPES:
            return None
        return (ANALYTIC_TYPES.index(self.kind), self.offset, self.amplitude, self.ramp_time, self.omega, self.step,
                self.step_period, self.n_steps)

    def __call__(self, t: float) -> Reference:
        """The reference at time t."""
        if self.kind != "waypoints":
            return Reference(*analytic_reference(*self._analytic, t))
        assert self.spline is not None
        tc = min(t, self.spline_end)
        moving = t < self.spline_end
        return Reference(
            float(self.spline(tc)),
            float(self.spline(tc, 1)) if moving else 0.0,
            float(self.spline(tc, 2)) if moving else 0.0,
        )
