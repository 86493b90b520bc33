"""Issue 4's "must be true": 5x better f_kin, convergence, Exp 4 within tau_m, Exp 1 no worse, other truths."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from cdm_console.calibration.fkin_procedure import FkinCalibration
from cdm_console.calibration.rig import Rig
from cdm_console.calibration.runner import run_to_end
from cdm_console.calibration.zero_offset_procedure import ZeroOffsetCalibration
from cdm_console.kits.lims_elbow import KIT
from cdm_console.sessions.store import ROOT_ENV
from cdm_console.sim.runner import run_to_end as run_experiment

from .conftest import cli_json


def test_both_procedures_make_fkin_five_times_better(calibrated: dict[str, Any]) -> None:
    assert calibrated["codes"] == (0, 0)
    fkin, zero = calibrated["fkin"], calibrated["zero"]
    assert zero["converged"] is True and 1 <= zero["rounds"] <= 6
    assert zero["id"] and zero["id"] != fkin["id"]
    assert zero["ideal_max_error_mm"] > 0.3  # the default truth: 0.2 % scale, 0.05 mm offset, 0.02 mm ripple
    assert zero["fkin_max_error_mm"] * 5.0 <= zero["ideal_max_error_mm"]
    assert zero["fkin_max_error_mm"] < fkin["fkin_max_error_mm"]  # the zero offset improves on the fit alone


@pytest.mark.parametrize("tau_m", [5.0, 7.0])
def test_exp4_with_the_calibration_keeps_tau_hat_within_tau_m(calibrated: dict[str, Any], tau_m: float,
                                                               monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(ROOT_ENV, str(calibrated["root"]))
    sim = KIT.build("exp4", "proposed", overrides={"tau_m": tau_m}, calibration="latest")
    assert sim.metadata()["calibration"] == calibrated["zero"]["id"]
    run_experiment(sim)
    m = sim.metrics()
    assert sim.health.ok
    assert max(abs(m["tau_hat_min_nm"]), abs(m["tau_hat_max_nm"])) <= tau_m
    assert m["tau_exceed_s"] == 0.0


@pytest.mark.parametrize("load_kg", [0.0, 0.7])
def test_exp1_mae_with_the_calibration_is_no_worse(calibrated: dict[str, Any], monkeypatch: pytest.MonkeyPatch,
                                                   load_kg: float) -> None:
    monkeypatch.setenv(ROOT_ENV, str(calibrated["root"]))
    mae = {}
    for calibration in ("none", "latest"):
        code, result = cli_json("run", "--experiment", "exp1", "--calibration", calibration,
                                "--set", f"load_kg={load_kg}")
        assert code == 0
        mae[calibration] = result["metrics"]["mae_deg"]
    assert mae["latest"] <= mae["none"]


PERTURBED = [
    ("true_fkin_scale", 0.004), ("true_fkin_scale", -0.002),
    ("true_fkin_offset_mm", 0.1), ("true_fkin_offset_mm", -0.05),
    ("true_fkin_ripple_mm", 0.04), ("true_fkin_ripple_mm", -0.02),
]


@pytest.mark.parametrize("overrides", [{name: value} for name, value in PERTURBED] + [
    {"joint_encoder_bits": 24, "motor_encoder_counts": 42000, "tension_resolution_n": 0.01},  # the rig's sensors
], ids=lambda o: ",".join(f"{k}={v}" for k, v in o.items()))
def test_another_truth_is_calibrated_as_well(root: Path, overrides: dict[str, float]) -> None:
    rig = Rig(overrides=overrides)
    run_to_end(FkinCalibration(rig))
    zero = run_to_end(ZeroOffsetCalibration(rig))
    truth = zero.truth()
    assert zero.converged
    assert truth["fkin_max_error_mm"] * 5.0 <= truth["ideal_max_error_mm"]
