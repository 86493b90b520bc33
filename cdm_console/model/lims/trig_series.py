"""Pinocchio's projected dynamics of the elbow as exact trigonometric series in phi = theta/2.

Each elbow joint turns phi = theta/2, so every rigid-body quantity of the 2-joint chain
(J(theta), g(theta), the Coriolis coefficient c(theta) with C th' = c th'^2, the tip position) is
a trigonometric polynomial in phi of low degree. We sample Pinocchio (crba, nonLinearEffects,
frame placements) on a uniform grid, take the coefficients by FFT, and check on other points
that the series reproduces Pinocchio to 1e-12; the compiled plant kernel then evaluates them.
Nothing is typed in by hand: change the URDF, and the series follow.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from cdm_console.jit import njit

HARMONICS = 6
"""Highest harmonic of phi kept; the elbow needs 2, the margin catches other geometries."""
SAMPLES = 32
RELATIVE_TOLERANCE = 1e-12


class SeriesError(ValueError):
    """The sampled function is not a trigonometric polynomial of the assumed degree."""


@dataclass(frozen=True)
class TrigSeries:
    """f(phi) = a[0] + sum_k a[k] cos(k phi) + b[k] sin(k phi), k = 1..K (b[0] unused)."""

    a: np.ndarray
    b: np.ndarray

    def __call__(self, theta: float) -> float:
        return series_value(self.a, self.b, 0.5 * theta)


def identify(function: Callable[[float], float], name: str) -> TrigSeries:
    """Coefficients of `function(theta)` (periodic in phi = theta/2), checked on off-grid points."""
    phis = 2.0 * math.pi * np.arange(SAMPLES) / SAMPLES
    samples = np.array([function(2.0 * phi) for phi in phis])
    spectrum = np.fft.rfft(samples) / SAMPLES
    a = np.zeros(HARMONICS + 1)
    b = np.zeros(HARMONICS + 1)
    a[0] = spectrum[0].real
    a[1:] = 2.0 * spectrum[1 : HARMONICS + 1].real
    b[1:] = -2.0 * spectrum[1 : HARMONICS + 1].imag
    scale = max(1e-300, float(np.max(np.abs(samples))))
    significant = [k for k in range(1, HARMONICS + 1) if max(abs(a[k]), abs(b[k])) > 1e-15 * scale]
    degree = max(significant, default=0)
    series = TrigSeries(a[: degree + 1].copy(), b[: degree + 1].copy())
    for theta in np.linspace(-3.0, 3.0, 13) + 0.0123:
        error = abs(series(theta) - function(theta))
        if error > RELATIVE_TOLERANCE * scale:
            raise SeriesError(f"{name}: not a trigonometric polynomial of degree {HARMONICS} in theta/2 "
                              f"(error {error:.2e} at theta = {theta:.3f})")
    return series


@njit(cache=True, aot=("f8(f8[:], f8[:], f8)",))
def series_value(a: np.ndarray, b: np.ndarray, phi: float) -> float:
    """Evaluate the series at phi (harmonics by the angle-addition recurrence)."""
    c1, s1 = math.cos(phi), math.sin(phi)
    ck, sk = 1.0, 0.0
    total = a[0]
    for k in range(1, a.shape[0]):
        ck, sk = ck * c1 - sk * s1, sk * c1 + ck * s1
        total += a[k] * ck + b[k] * sk
    return total
