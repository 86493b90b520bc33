"""The motor drive's position loop (the paper's cable loop, eqs. 11 and 22), run at the drive rate.

The joint-loop computer sends, once per control period, a position set-point with its velocity,
a torque offset and the loop gains (Elmo cyclic synchronous position mode with velocity and torque
offsets). Between set-points the drive extrapolates the position linearly with the velocity.
The drive reads its own motor encoder at every drive period:

    u = u_ff - K1 (q - q_d(t)) - K2 (dq - dq_d)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cdm_console.jit import njit


@dataclass(frozen=True)
class DriveCommand:
    """What the joint loop sends to the drive each control period (motor side, SI)."""

    q_d: float
    """Motor position set-point (rad, zeroed coordinates)."""
    dq_d: float
    """Set-point velocity (rad/s)."""
    torque_offset: float
    """Feed-forward torque u_ff (N·m): rho 2 k l + J_rho ddq_d for the proposed controller."""
    k1: float
    """Position gain K1 (N·m/rad)."""
    k2: float
    """Velocity gain K2 (N·m·s/rad)."""


HOLD = DriveCommand(0.0, 0.0, 0.0, 0.0, 0.0)


def pack(command: DriveCommand) -> np.ndarray:
    """The command as the array the compiled plant kernel reads."""
    return np.array([command.q_d, command.dq_d, command.torque_offset, command.k1, command.k2])


@njit(cache=True)
def drive_torque(command: np.ndarray, command_time: float, t: float, q: float, dq: float) -> float:
    """Motor torque u at time t from the measured motor position and velocity (packed command)."""
    q_ref = command[0] + command[1] * (t - command_time)
    return command[2] - command[3] * (q - q_ref) - command[4] * (dq - command[1])
