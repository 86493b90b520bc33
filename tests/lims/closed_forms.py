"""Closed forms the LIMS dynamics tests compare Pinocchio and the compiled series with (test-only)."""

from __future__ import annotations

import math

from cdm_console.model.lims.description import LinkInertia
from cdm_console.model.lims.dynamics import ElbowDynamics
from cdm_console.model.lims.trig_series import TrigSeries


def combined_link(link: LinkInertia, load_kg: float, tip_distance_m: float) -> LinkInertia:
    """The link with a point load at the tip, as one rigid body (mass, CoM distance, J about CoM)."""
    mass = link.mass_kg + load_kg
    com = (link.mass_kg * link.com_distance_m + load_kg * tip_distance_m) / mass
    inertia = (
        link.inertia_com_kgm2
        + link.mass_kg * (link.com_distance_m - com) ** 2
        + load_kg * (tip_distance_m - com) ** 2
    )
    return LinkInertia(mass, com, inertia)


def coriolis_times_rate(dynamics: ElbowDynamics, theta: float, dtheta: float) -> float:
    """C(theta, dtheta) dtheta from live Pinocchio: h(theta, dtheta) - g(theta)."""
    return dynamics.terms(theta, dtheta)[1] - dynamics.terms(theta, 0.0)[1]


def series_slope(series: TrigSeries, theta: float) -> float:
    """d f / d theta of a series in phi = theta/2, term by term."""
    phi = 0.5 * theta
    return sum(0.5 * k * (series.b[k] * math.cos(k * phi) - series.a[k] * math.sin(k * phi))
               for k in range(1, len(series.a)))
