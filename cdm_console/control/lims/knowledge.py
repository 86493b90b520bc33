"""What a LIMS elbow controller may know: nominal parameters, measurements' conventions, kinematics.

The kinematics f_kin comes from one of the knowledge modes: `none` (the ideal 2nd sin(theta/2)/rho),
`oracle` (the plant's true f_kin, a documented reference for what calibration can at best
achieve, never the default) or a saved calibration.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

from cdm_console.jit import register_jitable
from cdm_console.model.lims.description import LinkInertia

G0 = 9.81
"""Gravity of the Appendix's regressor (m/s²)."""


@register_jitable
def nominal_dl_dtheta(n_segments: float, d_m: float, theta: float) -> float:
    """Nominal d l / d theta = -n d cos(theta/2) (eq. 18)."""
    return -n_segments * d_m * math.cos(0.5 * theta)


@register_jitable
def motor_target(torque: float, kbar_n_per_m: float, dl_dtheta: float, rho_m: float, fkin: float) -> float:
    """q_d of eq. (19) from the torque wanted, k-bar, dl/dtheta and f_kin at theta."""
    return torque / (2.0 * kbar_n_per_m * -dl_dtheta) / rho_m + fkin


@register_jitable
def elbow_regressor(h_m: float, theta: float, dtheta: float, ddtheta: float) -> tuple[float, float, float]:
    """Y(theta, dtheta, ddtheta) of the Appendix, so that Y p = J th'' + C th' + g, p = [m e, m, m e^2 + J_c]."""
    half = 0.5 * (theta + 0.5 * math.pi)
    return (
        h_m * math.cos(half) * ddtheta - 0.25 * h_m * math.sin(half) * dtheta * dtheta - G0 * math.cos(theta),
        0.25 * h_m * h_m * ddtheta - 0.5 * G0 * h_m * math.sin(half),
        ddtheta,
    )


class Kinematics(Protocol):
    """Motor angle at zero cable deformation as a function of the joint angle."""

    def fkin(self, theta: float) -> float:
        """f_kin(theta) (rad)."""

    def dfkin(self, theta: float) -> float:
        """d f_kin / d theta."""


@dataclass(frozen=True)
class Measurement:
    """What the controller reads each tick: joint and motor encoders (no tensions)."""

    theta: float
    dtheta: float
    q: float
    """Motor position the drive reports (rad at the drum), zeroed by its homing at theta = 0."""
    dq: float
    q_m: float
    """Raw motor position: the same encoder with an unknown offset (what the calibration reads)."""


@dataclass(frozen=True)
class ElbowKnowledge:
    """Nominal model and kinematics handed to a controller."""

    rho_m: float
    n_segments: int
    d_m: float
    h_m: float
    stiffness_n_per_m: float
    drum_inertia_kgm2: float
    link: LinkInertia
    kinematics: Kinematics
    source: str
    """'none', 'oracle' or a calibration id."""

    def dl_dtheta(self, theta: float) -> float:
        """Nominal d l / d theta = -n d cos(theta/2) (eq. 18), used to turn torque into deformation."""
        return nominal_dl_dtheta(self.n_segments, self.d_m, theta)

    def motor_target(self, theta: float, torque: float, kbar_n_per_m: float) -> float:
        """q_d of eq. (19): the motor angle that makes the cables produce `torque` at theta."""
        return motor_target(torque, kbar_n_per_m, self.dl_dtheta(theta), self.rho_m, self.kinematics.fkin(theta))

    def initial_parameters(self) -> list[float]:
        """p = [m e, m, m e^2 + J_c] from the nominal link (Appendix)."""
        m, e, jc = self.link.mass_kg, self.link.com_distance_m, self.link.inertia_com_kgm2
        return [m * e, m, m * e * e + jc]

    def regressor(self, theta: float, dtheta: float, ddtheta: float) -> tuple[float, float, float]:
        """Y(theta, dtheta, ddtheta) of the Appendix, so that Y p = J th'' + C th' + g."""
        return elbow_regressor(self.h_m, theta, dtheta, ddtheta)
