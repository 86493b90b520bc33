"""External loads on a link tip: a hand pulling through a spring-damper, and a breakable stick.

Both act on the plant as a generalized joint torque. The hand is a point in the world the tip
is pulled toward (the console's drag handle, or Experiment 4's scripted virtual hand). The stick
is a stiff one-sided contact at a joint angle; above its break force it breaks for good.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cdm_console.sim.lims import kernel


@dataclass
class HandSpring:
    """Spring-damper between the tip and a hand point (world frame); inactive when target is None."""

    stiffness_n_per_m: float = 400.0
    damping_n_s_per_m: float = 4.0
    target_world_m: np.ndarray | None = None

    def force(self, tip_m: np.ndarray, tip_velocity_m_s: np.ndarray) -> np.ndarray:
        """Force on the tip (N, world frame)."""
        if self.target_world_m is None:
            return np.zeros(3)
        return self.stiffness_n_per_m * (self.target_world_m - tip_m) - self.damping_n_s_per_m * tip_velocity_m_s


class Stick:
    """A one-sided stop at `angle_rad`, touched at `lever_m` from the joint; breaks above `break_force_n`.

    The contact is a stiff penalty spring with a little damping, acting only while the link
    presses into the stick (never pulling); `blocks_decreasing` says which side the link is on.
    Its state lives in the packed array the compiled plant kernel updates (peak force, broken).
    """

    def __init__(self, angle_rad: float, lever_m: float, break_force_n: float, *, blocks_decreasing: bool = True,
                 stiffness_n_per_m: float = 2.0e4, damping_n_s_per_m: float = 5.0) -> None:
        self.packed = np.zeros(kernel.STICK_SIZE)
        self.packed[kernel.STICK_ACTIVE] = 1.0
        self.packed[kernel.STICK_ANGLE] = angle_rad
        self.packed[kernel.STICK_LEVER] = lever_m
        self.packed[kernel.STICK_STIFFNESS] = stiffness_n_per_m
        self.packed[kernel.STICK_DAMPING] = damping_n_s_per_m
        self.packed[kernel.STICK_SIGN] = 1.0 if blocks_decreasing else -1.0
        self.packed[kernel.STICK_BREAK_FORCE] = break_force_n
        self.events: list[str] = []

    @property
    def angle_rad(self) -> float:
        """Joint angle at which the link meets the stick."""
        return float(self.packed[kernel.STICK_ANGLE])

    @property
    def break_force_n(self) -> float:
        """Force above which the stick breaks."""
        return float(self.packed[kernel.STICK_BREAK_FORCE])

    @break_force_n.setter
    def break_force_n(self, value: float) -> None:
        self.packed[kernel.STICK_BREAK_FORCE] = value

    @property
    def broken(self) -> bool:
        """Whether the stick has broken (for good)."""
        return bool(self.packed[kernel.STICK_BROKEN])

    @property
    def peak_force_n(self) -> float:
        """Largest contact force so far."""
        return float(self.packed[kernel.STICK_PEAK])

    def contact_force(self, theta: float, dtheta: float) -> float:
        """Normal contact force (N, >= 0) at joint angle theta and rate dtheta."""
        return kernel.stick_force(theta, dtheta, self.packed)

    def note_break(self) -> None:
        """Log the break once, after the kernel reported it."""
        if self.broken and not self.events:
            self.events.append(f"t = {self.packed[kernel.STICK_BREAK_TIME]:.3f} s: stick broke "
                               f"(limit {self.break_force_n:g} N)")
