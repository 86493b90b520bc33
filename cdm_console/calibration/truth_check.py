"""How good a calibration is, judged against the SIMULATED plant's true f_kin (simulation truth only).

This is the one place the calibration package reads the plant's truth, and only to report:
nothing computed here flows back into a procedure or a controller. On a real rig these two
numbers do not exist.
"""

from __future__ import annotations

import math

import numpy as np

from cdm_console.control.lims.knowledge import Kinematics
from cdm_console.model.lims.cables import ideal_fkin
from cdm_console.model.lims.description import LimsDescription
from cdm_console.params import ParamSet
from cdm_console.sim.lims.simulation import true_fkin

LABEL = "simulation truth: max over the calibrated range of rho |f - f_true| (cable length)"


def cable_length_error_mm(kinematics: Kinematics, truth_params: ParamSet, description: LimsDescription,
                          low_deg: float, high_deg: float) -> float:
    """max |rho (f(theta) - f_true(theta))| over [low, high] deg, in mm."""
    truth = true_fkin(truth_params, description)
    thetas = np.radians(np.linspace(low_deg, high_deg, 4 * round(high_deg - low_deg) + 1))
    worst = max(abs(kinematics.fkin(float(t)) - truth.fkin(float(t))) for t in thetas)
    return 1e3 * description.rho_m * worst


def truth_report(kinematics: Kinematics, truth_params: ParamSet, description: LimsDescription,
                 low_deg: float, high_deg: float) -> dict[str, float | str]:
    """The calibrated and the ideal kinematics' errors against the plant's truth (mm), labelled."""
    ideal = ideal_fkin(description.n_segments, description.d_m, description.rho_m)
    fitted = cable_length_error_mm(kinematics, truth_params, description, low_deg, high_deg)
    baseline = cable_length_error_mm(ideal, truth_params, description, low_deg, high_deg)
    return {
        "fkin_max_error_mm": round(fitted, 6),
        "ideal_max_error_mm": round(baseline, 6),
        "improvement": round(baseline / fitted, 3) if fitted > 0.0 else math.inf,
        "label": LABEL,
    }


def truth_curve_mm(truth_params: ParamSet, description: LimsDescription, thetas: np.ndarray) -> np.ndarray:
    """rho (f_true - f_ideal) in mm at `thetas` (rad): the simulated plant's truth, for plotting only."""
    truth = true_fkin(truth_params, description)
    ideal = ideal_fkin(description.n_segments, description.d_m, description.rho_m)
    return np.array([1e3 * description.rho_m * (truth.fkin(float(t)) - ideal.fkin(float(t))) for t in thetas])
