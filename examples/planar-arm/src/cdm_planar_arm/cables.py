"""The antagonistic cable pair: two Hooke cables on one motor drum and one joint pulley, each going slack.

With s = r_m q - r_j theta (how far the motor has wound the '+' cable beyond the joint), the
tensions are T+ = max(0, F0 + k s) and T- = max(0, F0 - k s); the pair turns the joint by
r_j (T+ - T-) and loads the motor by -r_m (T+ - T-). While both are taut the joint torque is
2 k r_j s: the stiffness that turns a torque into a motor set-point.
"""

from __future__ import annotations

import numpy as np


def pair_tensions(stiffness: float, pretension: float, stretch: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(T+, T-) in N for stretch s (m), per pair."""
    return np.maximum(0.0, pretension + stiffness * stretch), np.maximum(0.0, pretension - stiffness * stretch)


def pair_energy(stiffness: float, pretension: float, stretch: np.ndarray) -> float:
    """Elastic energy (J) of every pair: each taut cable stores T² / 2k (a slack one nothing)."""
    plus, minus = pair_tensions(stiffness, pretension, stretch)
    return float(np.sum(plus**2 + minus**2) / (2.0 * stiffness))
