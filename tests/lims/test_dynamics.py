"""Pinocchio's projected 2-joint model reproduces the Appendix closed forms of paper 000.

Sign conventions (stated once): theta > 0 lowers the forearm; theta_a = theta + pi/2 is the bend
from the straight arm; the equation of motion is J th'' + (B0 + C) th' + g = tau with
g(theta) = dV/dtheta, exactly the Appendix's form, so no sign flips are needed.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cdm_console.model.lims.dynamics import ElbowDynamics

from .closed_forms import combined_link, coriolis_times_rate, series_slope

G0 = 9.81
CONFIGURATIONS = [(theta, rate) for theta in np.linspace(-1.5, 1.5, 25) for rate in (-3.0, 0.7)]


def appendix(link, h: float, theta: float, rate: float) -> tuple[float, float, float]:
    """(J, C th', g) of the Appendix for a link (m, e, J_c)."""
    m, e, jc = link.mass_kg, link.com_distance_m, link.inertia_com_kgm2
    half = 0.5 * (theta + 0.5 * math.pi)
    inertia = jc + m * (0.25 * h * h + e * e + h * e * math.cos(half))
    coriolis = -0.25 * m * h * e * math.sin(half) * rate * rate
    gravity = -m * G0 * (e * math.cos(theta) + 0.5 * h * math.sin(half))
    return inertia, coriolis, gravity


@pytest.mark.parametrize("load_kg", [0.0, 0.7, 1.5])
def test_pinocchio_matches_appendix(description, load_kg: float) -> None:
    dynamics = ElbowDynamics(description, load_kg)
    link = combined_link(description.link, load_kg, description.tip_distance_m)
    for theta, rate in CONFIGURATIONS:
        inertia, coriolis, gravity = appendix(link, description.h_m, theta, rate)
        j_pin, _ = dynamics.terms(theta, rate)
        assert j_pin == pytest.approx(inertia, rel=1e-9)
        assert dynamics.gravity(theta) == pytest.approx(gravity, rel=1e-9)
        assert coriolis_times_rate(dynamics, theta, rate) == pytest.approx(coriolis, rel=1e-9, abs=1e-12)


def test_regressor_times_true_parameters_is_pinocchio(description) -> None:
    """Y(th, th', th'') p (Appendix) equals Pinocchio's J th'' + C th' + g for the true p."""
    from cdm_console.kits.lims_elbow import KIT
    from cdm_console.params import ParamSet

    knowledge = KIT.knowledge(ParamSet.of(KIT.declared_params("exp1", "proposed")), "none")
    dynamics = ElbowDynamics(description, 0.0)
    m, e, jc = description.link.mass_kg, description.link.com_distance_m, description.link.inertia_com_kgm2
    p = (m * e, m, m * e * e + jc)
    rng = np.random.default_rng(3)
    for theta, rate, accel in rng.uniform([-1.5, -4, -30], [1.5, 4, 30], size=(20, 3)):
        y = knowledge.regressor(theta, rate, accel)
        inertia, bias = dynamics.terms(theta, rate)
        assert sum(yi * pi for yi, pi in zip(y, p, strict=True)) == pytest.approx(inertia * accel + bias, rel=1e-9)


@pytest.mark.parametrize("load_kg", [0.0, 1.5])
def test_compiled_series_reproduce_live_pinocchio(description, load_kg: float) -> None:
    """The plant kernel's series (identified from Pinocchio) agree with live Pinocchio to 1e-12."""
    dynamics = ElbowDynamics(description, load_kg)
    series = dynamics.series
    for theta, rate in CONFIGURATIONS:
        inertia, bias = dynamics.terms(theta, rate)
        assert series.inertia(theta) == pytest.approx(inertia, rel=1e-12)
        assert series.gravity(theta) + series.coriolis(theta) * rate**2 == pytest.approx(bias, rel=1e-11, abs=1e-13)
        tip, dtip = dynamics.tip_kinematics(theta)
        assert series.tip_x(theta) == pytest.approx(tip[0], abs=1e-13)
        assert series_slope(series.tip_z, theta) == pytest.approx(dtip[2], abs=1e-12)


def test_tip_is_244_mm_from_the_rolling_centre(description) -> None:
    dynamics = ElbowDynamics(description)
    for theta in (-0.5, 0.0, 0.9):
        tip, _ = dynamics.tip_kinematics(theta)
        angle = -math.pi / 4 + theta / 2  # the rolling centre's direction about +y
        centre = description.h_m * np.array([math.cos(angle), 0.0, -math.sin(angle)])
        assert np.linalg.norm(tip - centre) == pytest.approx(0.244, abs=1e-12)
