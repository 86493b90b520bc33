"""Planar kinematics of the 3-link serial arm: forward kinematics, inverse kinematics, tip Jacobian.

All three revolute axes are parallel (the paper's y axis); the model works in planar coordinates
(x, y) with gravity along -y, which are the world's (x, z) (see urdf.py). Link k's angle from the
horizontal is s_k = q_1 + ... + q_k.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ArmGeometry:
    """Link lengths (joint to joint, and joint 3 to the charging-plug tip); joint 1 at the origin."""

    lengths_m: tuple[float, float, float]
    elbow_sign: float = 1.0
    """+1: inverse kinematics picks q2 > 0 (elbow turning counter-clockwise); -1 the other branch."""

    def joint_positions(self, q: np.ndarray) -> np.ndarray:
        """(4, 2) positions of joints 1, 2, 3 and the plug tip, world frame."""
        return np.array(self._points(q))

    def _points(self, q: np.ndarray) -> list[tuple[float, float]]:
        """`joint_positions` as Python floats, for the loops below (numpy scalars are slow one by one)."""
        points = [(0.0, 0.0)]
        x = y = s = 0.0
        for k in range(3):
            s += q[k]
            x += self.lengths_m[k] * math.cos(s)
            y += self.lengths_m[k] * math.sin(s)
            points.append((x, y))
        return points

    def tip_pose(self, q: np.ndarray) -> np.ndarray:
        """(x, y, phi): plug tip position and the plug-axis angle from the horizontal."""
        tip = self._points(q)[3]
        return np.array([tip[0], tip[1], q[0] + q[1] + q[2]])

    def tip_jacobian(self, q: np.ndarray) -> np.ndarray:
        """(3, 3) d(x, y, phi)/dq: column i is (z x (tip - p_i), 1)."""
        points = self._points(q)
        (tx, ty), joints = points[3], points[:3]
        return np.array([[-(ty - y) for _, y in joints], [tx - x for x, _ in joints], [1.0, 1.0, 1.0]])

    def tip_jacobian_dot(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """(3, 3) time derivative of `tip_jacobian` along the joint velocity `qd`."""
        points = self._points(q)
        rates = [float(v) for v in qd]
        # velocity of every joint point: v_j = sum_{i<j} z x (p_j - p_i) qd_i
        velocities = []
        for j, (xj, yj) in enumerate(points):
            vx = vy = 0.0
            for i in range(min(j, 3)):
                xi, yi = points[i]
                vx += -(yj - yi) * rates[i]
                vy += (xj - xi) * rates[i]
            velocities.append((vx, vy))
        (tvx, tvy), joints = velocities[3], velocities[:3]
        return np.array([[-(tvy - vy) for _, vy in joints], [tvx - vx for vx, _ in joints], [0.0, 0.0, 0.0]])

    def inverse(self, pose: np.ndarray) -> np.ndarray:
        """Joint angles placing the plug tip at (x, y) with axis angle phi; ValueError if unreachable."""
        x, y, phi = pose
        l1, l2, l3 = self.lengths_m
        wx = x - l3 * math.cos(phi)
        wy = y - l3 * math.sin(phi)
        c2 = (wx * wx + wy * wy - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
        if not -1.0 <= c2 <= 1.0:
            raise ValueError(f"pose {tuple(pose)} is out of reach (cos q2 = {c2:.3f})")
        q2 = self.elbow_sign * math.acos(c2)
        q1 = math.atan2(wy, wx) - math.atan2(l2 * math.sin(q2), l1 + l2 * math.cos(q2))
        return np.array([q1, q2, phi - q1 - q2])
