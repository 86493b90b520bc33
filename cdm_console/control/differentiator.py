"""Arbitrary-order robust exact differentiator (Levant), third order as in paper 000 eq. (15).

Estimates f, f', f'', f''' of a sampled signal f whose fourth derivative is bounded by L.
Integrated with explicit Euler at the controller's sample period, optionally in sub-steps.
The update laws are plain functions (`levant_update`, `low_pass`) that the classes call and the
compiled LIMS tick compiles (numba's `register_jitable`): written once.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from cdm_console.jit import register_jitable


@register_jitable
def levant_update(z0: float, z1: float, z2: float, z3: float, value: float, lipschitz: float, lam0: float,
                  lam1: float, lam2: float, lam3: float, dt: float,
                  substeps: int) -> tuple[float, float, float, float]:
    """The estimates (z0..z3) after one sample `value`, integrated in `substeps` Euler steps over dt."""
    g3, g2, g1, g0 = lam3 * lipschitz**0.25, lam2 * lipschitz**0.5, lam1 * lipschitz**0.75, lam0 * lipschitz
    h = dt / substeps
    for _ in range(substeps):
        e = z0 - value
        a = abs(e)
        sgn = math.copysign(1.0, e) if e != 0.0 else 0.0
        r = a**0.25
        d0 = -g3 * r * r * r * sgn + z1
        d1 = -g2 * r * r * sgn + z2
        d2 = -g1 * r * sgn + z3
        d3 = -g0 * sgn
        z0, z1, z2, z3 = z0 + h * d0, z1 + h * d1, z2 + h * d2, z3 + h * d3
    return z0, z1, z2, z3


@register_jitable
def low_pass(y: float, x: float, tau_s: float, dt: float) -> float:
    """The first-order low-pass output after sample x (backward Euler; tau 0 passes x through)."""
    return x if tau_s <= 0.0 else y + dt / (tau_s + dt) * (x - y)


@dataclass
class SlidingModeDifferentiator:
    """z_i -> f^(i) in finite time for |f''''| <= lipschitz (eq. 15)."""

    lipschitz: float
    lambdas: tuple[float, float, float, float]
    """(lambda0, lambda1, lambda2, lambda3) as numbered in the paper."""
    dt: float
    substeps: int = 1
    z: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 0.0])

    def reset(self, value: float) -> None:
        """Start at rest on `value`."""
        self.z = [value, 0.0, 0.0, 0.0]

    def update(self, value: float) -> list[float]:
        """Feed one sample; returns [f, f', f'', f'''] estimates."""
        self.z = list(levant_update(*self.z, value, self.lipschitz, *self.lambdas, self.dt, self.substeps))
        return self.z


@dataclass
class LowPass:
    """First-order low-pass filter with time constant `tau_s`, discretised at `dt` (backward Euler)."""

    tau_s: float
    dt: float
    y: float = 0.0

    def update(self, x: float) -> float:
        """Feed one sample, return the filtered value."""
        self.y = low_pass(self.y, x, self.tau_s, self.dt)
        return self.y
