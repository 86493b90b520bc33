"""Cable kinematics and Hooke cables with pretension and slack (paper 000, eqs. 1, 2, 4).

Cable deformation l = rho (q - f_kin(theta)); cable 1 stretches by l, cable 2 by -l:
    F1 = max(0, F_p + k l),  F2 = max(0, F_p - k l),  tau = -(dl/dtheta) (F1 - F2).

The laws are written once, as `fkin_terms` and `cable_tensions`: plain Python here, compiled into
the plant kernel and the compiled tick (numba's `register_jitable`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cdm_console.jit import register_jitable


@register_jitable
def fkin_terms(amplitude: float, offset: float, ripple: float, theta: float, sin_half: float,
               cos_half: float) -> tuple[float, float]:
    """(f_kin, d f_kin / d theta) in motor radians; sin_half, cos_half = sin, cos(theta / 2), which the
    plant kernel has at hand already."""
    value = amplitude * sin_half + offset
    slope = 0.5 * amplitude * cos_half
    if ripple != 0.0:
        value += ripple * math.sin(3.0 * theta)
        slope += 3.0 * ripple * math.cos(3.0 * theta)
    return value, slope


@register_jitable
def cable_tensions(stiffness_n_per_m: float, pretension_n: float, rho_m: float,
                   motor_excess_rad: float) -> tuple[float, float]:
    """(F1, F2) of the antagonistic pair, each clipped at zero tension, for the deformation
    l = rho (q - f_kin(theta)) given as rho and the motor excess q - f_kin(theta)."""
    stretch = stiffness_n_per_m * rho_m * motor_excess_rad
    return max(0.0, pretension_n + stretch), max(0.0, pretension_n - stretch)


@dataclass(frozen=True)
class FkinModel:
    """Motor angle that leaves the cables unstretched, as a function of theta (rad -> rad).

    f_kin(theta) = (1 + scale) 2 n d sin(theta/2) / rho + offset/rho + ripple sin(3 theta)/rho.
    The ideal kinematics (paper's Fig. 1) has scale = offset = ripple = 0; the simulated plant's
    true kinematics carries the small documented perturbation of robot.yaml's plant_truth.
    """

    n_segments: int
    d_m: float
    rho_m: float
    scale: float = 0.0
    offset_m: float = 0.0
    ripple_m: float = 0.0

    def __post_init__(self) -> None:
        # Coefficients in motor radians, precomputed: f_kin is evaluated four times per plant step.
        object.__setattr__(self, "_amplitude", (1.0 + self.scale) * 2.0 * self.n_segments * self.d_m / self.rho_m)
        object.__setattr__(self, "_offset", self.offset_m / self.rho_m)
        object.__setattr__(self, "_ripple", self.ripple_m / self.rho_m)

    @property
    def coefficients(self) -> tuple[float, float, float]:
        """(amplitude, offset, ripple) in motor radians, the arguments of `fkin_terms`."""
        return self._amplitude, self._offset, self._ripple

    def evaluate(self, theta: float) -> tuple[float, float]:
        """(f_kin(theta), d f_kin / d theta) in one go."""
        return fkin_terms(self._amplitude, self._offset, self._ripple, theta, math.sin(0.5 * theta),
                          math.cos(0.5 * theta))

    def fkin(self, theta: float) -> float:
        """f_kin(theta) (rad of motor)."""
        return self.evaluate(theta)[0]

    def dfkin(self, theta: float) -> float:
        """d f_kin / d theta."""
        return self.evaluate(theta)[1]


def ideal_fkin(n_segments: int, d_m: float, rho_m: float) -> FkinModel:
    """The paper's ideal kinematics 2 n d sin(theta/2) / rho."""
    return FkinModel(n_segments, d_m, rho_m)


@dataclass(frozen=True)
class HookeCables:
    """The antagonistic pair: same stiffness and pretension, each clipped at zero tension."""

    stiffness_n_per_m: float
    pretension_n: float

    def tensions(self, deformation_m: float) -> tuple[float, float]:
        """(F1, F2) for cable deformation l."""
        return cable_tensions(self.stiffness_n_per_m, self.pretension_n, 1.0, deformation_m)

    def elastic_energy(self, deformation_m: float) -> float:
        """Strain energy relative to l = 0 (J); consistent with `tensions`, including slack."""
        k, fp, stretch = self.stiffness_n_per_m, self.pretension_n, deformation_m
        # Each cable's energy is the integral of its tension over its own stretch; a slack cable
        # stores nothing beyond the point where its tension reached zero.
        return _cable_energy(k, fp, stretch) + _cable_energy(k, fp, -stretch)


def _cable_energy(k: float, fp: float, stretch: float) -> float:
    """Integral of max(0, fp + k s) ds from 0 to `stretch`."""
    slack_at = -fp / k
    s = max(stretch, slack_at)
    return fp * s + 0.5 * k * s * s
