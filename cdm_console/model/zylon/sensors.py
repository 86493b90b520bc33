"""The sampled sensor model of the Zylon arm: what a full-state controller could actually read.

Joint angles from encoders of `joint_encoder_bits`, joint rates by the backward difference of two
readings one sample apart, and the cable strains sigma1, sigma2 from tension readings of
`tension_resolution_n` divided by the nominal K_1 (sigma2 is internal to the four-element cable;
reading it this way is the paper's full-state assumption, made explicit).
"""

from __future__ import annotations

import math

import numpy as np


class FullStateSensors:
    """Quantised, sampled readings of x = (sigma1, sigma2, q, q_dot) as one vector of 4 n values."""

    def __init__(self, n: int, joint_encoder_bits: int, tension_resolution_n: float, k1_n: np.ndarray,
                 period_s: float) -> None:
        self.n = n
        self.joint_step = 2.0 * math.pi / 2**joint_encoder_bits
        self.strain_step = tension_resolution_n / np.asarray(k1_n, dtype=float)
        self.period_s = period_s
        self._last_q: np.ndarray | None = None

    def read(self, state: np.ndarray) -> np.ndarray:
        """The measurement of the true state vector (sigma1, sigma2, q, q_dot)."""
        n = self.n
        sigma = np.round(state[: 2 * n] / np.tile(self.strain_step, 2)) * np.tile(self.strain_step, 2)
        q = np.round(state[2 * n : 3 * n] / self.joint_step) * self.joint_step
        rate = np.zeros(n) if self._last_q is None else (q - self._last_q) / self.period_s
        self._last_q = q
        return np.concatenate((sigma, q, rate))
