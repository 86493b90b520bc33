"""Sensors of the LIMS elbow rig: the joint encoder, the motor encoder seen by the PC, tension sensors.

Each non-ideality is off by default (resolution 0 = ideal). Quantised encoders report the
velocity as the difference of successive readings over the control period, as the PC does.
The drive's own encoder (in the plant kernel) and the compiled tick read through the same
`quantise` and `differenced_reading` (numba's `register_jitable`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cdm_console.jit import register_jitable


@register_jitable
def quantise(value: float, step: float) -> float:
    """Round down to the sensor's resolution (step 0 = ideal)."""
    return value if step <= 0.0 else math.floor(value / step) * step


@register_jitable
def differenced_reading(position: float, velocity: float, step: float, last: float, has_last: bool,
                        period_s: float) -> tuple[float, float, float, bool]:
    """(reading, velocity estimate, new last reading, new has-last): ideal when step is 0, else the
    quantised position and the backward difference of successive readings (0 at the first)."""
    if step <= 0.0:
        return position, velocity, last, has_last
    reading = quantise(position, step)
    estimate = (reading - last) / period_s if has_last else 0.0
    return reading, estimate, reading, True


@dataclass
class DifferencingEncoder:
    """Position sensor with resolution `step`; velocity by backward difference when quantised."""

    step: float
    period_s: float
    last: float = 0.0
    """The previous quantised reading (valid when `has_last`)."""
    has_last: bool = False

    def read(self, position: float, velocity: float) -> tuple[float, float]:
        """(reading, velocity estimate)."""
        reading, estimate, self.last, self.has_last = differenced_reading(
            position, velocity, self.step, self.last, self.has_last, self.period_s)
        return reading, estimate


def encoder_step(bits: int) -> float:
    """Angle resolution of a `bits`-bit-per-turn encoder (0 bits = ideal)."""
    return 0.0 if bits <= 0 else 2.0 * math.pi / (1 << bits)


def counts_step(counts_per_rev: int) -> float:
    """Angle resolution of an encoder with `counts_per_rev` counts per turn (0 = ideal)."""
    return 0.0 if counts_per_rev <= 0 else 2.0 * math.pi / counts_per_rev
