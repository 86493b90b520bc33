"""The EV-charging path of Sec. 6.2.1: a circular arc P0P1, then the tangent line P1P2 into the port.

Arc: radius R and central angle psi, arc length on a cubic rest-to-rest profile, the plug angle
going from phi0 to phi1 on the same cubic. Line: along the plug axis at phi1 (tangent to the arc
at P1), distance on a trapezoidal velocity profile. The arc turns counter-clockwise so that its
tangent at P1 is phi1 (assumption: Figure 6 is missing from the text). Both profiles start and
stop at rest, so the acceleration jumps at t = 0, at the arc's end and at the line's corners.
Joint references come from the inverse kinematics with q_dot = Jx^-1 x_dot and
q_ddot = Jx^-1 (x_ddot - Jx_dot q_dot).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from cdm_console.model.cdsm.geometry import ArmGeometry


@dataclass(frozen=True)
class ChargingPath:
    """Task-space trajectory of the plug tip: (x, y, phi) and its first two derivatives."""

    centre_m: tuple[float, float]
    """Centre of the arc in the world frame."""
    radius_m: float
    central_angle_rad: float
    phi0_rad: float
    phi1_rad: float
    arc_duration_s: float
    line_length_m: float
    line_duration_s: float
    line_blend_fraction: float = 1.0 / 3.0
    """Share of the line's duration spent accelerating (and again decelerating)."""

    @property
    def duration_s(self) -> float:
        return self.arc_duration_s + self.line_duration_s

    def distance_m(self, point: np.ndarray) -> float:
        """Shortest distance from a point to the planned path (arc P0P1 or segment P1P2)."""
        centre = np.array(self.centre_m)
        rel = point - centre
        # angle of the point around the centre, measured like the arc's parameter gamma - pi/2
        gamma0 = self.phi1_rad - self.central_angle_rad
        angle = math.atan2(rel[0], -rel[1]) - gamma0
        angle = (angle + math.pi) % (2 * math.pi) - math.pi
        p0, p1, direction = self._ends
        if 0.0 <= angle <= self.central_angle_rad:
            arc = abs(float(np.hypot(*rel)) - self.radius_m)
        else:
            arc = min(float(np.hypot(*(point - p0))), float(np.hypot(*(point - p1))))
        along = min(max(float((point - p1) @ direction), 0.0), self.line_length_m)
        line = float(np.hypot(*(point - p1 - along * direction)))
        return min(arc, line)

    @cached_property
    def _ends(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """P0, P1 and the line's direction (fixed for the path; `distance_m` runs every tick)."""
        p0, p1 = self._arc(0.0)[0][:2], self._arc(self.arc_duration_s)[0][:2]
        return p0, p1, np.array([math.cos(self.phi1_rad), math.sin(self.phi1_rad)])

    def pose(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(pose, velocity, acceleration) of (x, y, phi) at time t (held at the ends)."""
        t = min(max(t, 0.0), self.duration_s)
        if t <= self.arc_duration_s:
            return self._arc(t)
        return self._line(t - self.arc_duration_s)

    def _arc(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        u, du, ddu = _cubic(t, self.arc_duration_s)
        length = self.radius_m * self.central_angle_rad
        s, sd, sdd = length * u, length * du, length * ddu
        gamma = self.phi1_rad - self.central_angle_rad + s / self.radius_m
        e = np.array([math.cos(gamma), math.sin(gamma)])
        n = np.array([-math.sin(gamma), math.cos(gamma)])
        pos = np.array(self.centre_m) - self.radius_m * n
        vel = sd * e
        acc = sdd * e + sd * sd / self.radius_m * n
        dphi = self.phi1_rad - self.phi0_rad
        return (
            np.array([pos[0], pos[1], self.phi0_rad + dphi * u]),
            np.array([vel[0], vel[1], dphi * du]),
            np.array([acc[0], acc[1], dphi * ddu]),
        )

    def _line(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        d, dd, ddd = _trapezoid(t, self.line_duration_s, self.line_length_m, self.line_blend_fraction)
        e = np.array([math.cos(self.phi1_rad), math.sin(self.phi1_rad)])
        p1 = self._arc(self.arc_duration_s)[0][:2]
        pos = p1 + d * e
        return (
            np.array([pos[0], pos[1], self.phi1_rad]),
            np.array([dd * e[0], dd * e[1], 0.0]),
            np.array([ddd * e[0], ddd * e[1], 0.0]),
        )


def _cubic(t: float, duration: float) -> tuple[float, float, float]:
    """Rest-to-rest cubic 3u^2 - 2u^3 from 0 to 1 and its time derivatives."""
    u = t / duration
    return 3 * u * u - 2 * u**3, (6 * u - 6 * u * u) / duration, (6 - 12 * u) / duration**2


def _trapezoid(t: float, duration: float, distance: float, blend: float) -> tuple[float, float, float]:
    """Trapezoidal velocity profile: accelerate for blend*T, cruise, decelerate for blend*T."""
    ta = blend * duration
    v = distance / (duration - ta)
    a = v / ta
    if t < ta:
        return 0.5 * a * t * t, a * t, a
    if t <= duration - ta:
        return 0.5 * a * ta * ta + v * (t - ta), v, 0.0
    r = duration - t
    return distance - 0.5 * a * r * r, a * r, -a


@dataclass(frozen=True)
class JointReference:
    """Joint-space reference from the task-space path through the inverse kinematics."""

    path: ChargingPath
    arm: ArmGeometry

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q_d, q_d_dot, q_d_ddot) at time t."""
        q, qd, qdd = self.table(np.array([t]))
        return q[0], qd[0], qdd[0]

    def table(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q_d, q_d_dot, q_d_ddot) at each of `times`, (n, 3) each: the two velocity solves run stacked (the
        same LAPACK call per time as one solve each)."""
        poses = [self.path.pose(t) for t in times]
        q = np.array([self.arm.inverse(pose) for pose, _, _ in poses])
        jac = np.array([self.arm.tip_jacobian(row) for row in q])
        qd = np.linalg.solve(jac, np.array([vel for _, vel, _ in poses])[..., None])[..., 0]
        rhs = np.array([acc - self.arm.tip_jacobian_dot(qk, qdk) @ qdk
                        for (_, _, acc), qk, qdk in zip(poses, q, qd, strict=True)])
        qdd = np.linalg.solve(jac, rhs[..., None])[..., 0]
        return q, qd, qdd
