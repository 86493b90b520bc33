"""Experiments 1-5 (paper 000, Sec. IV) in simulation: the orderings and bounds the paper reports."""

from __future__ import annotations

import pytest

from .conftest import run


@pytest.mark.parametrize("load_kg", [0.0, 0.7, 1.5])
def test_exp1_proposed_beats_pid_beats_kinematics(load_kg: float) -> None:
    mae = {c: run("exp1", c, load_kg=load_kg)["mae_deg"] for c in ("proposed", "pid", "kinematics")}
    assert mae["proposed"] < mae["pid"] < mae["kinematics"], mae


@pytest.mark.parametrize("omega", [6.283185307179586, 9.42477796076938])
def test_exp2_proposed_beats_pid_at_2pi_and_3pi(omega: float) -> None:
    proposed = run("exp2", "proposed", omega=omega)["mae_deg"]
    pid = run("exp2", "pid", omega=omega)["mae_deg"]
    assert proposed < pid


@pytest.mark.parametrize("tau_m", [5.0, 7.0])
def test_exp4_oracle_keeps_the_torque_bound(tau_m: float) -> None:
    metrics = run("exp4", "proposed", calibration="oracle", tau_m=tau_m)
    assert metrics["tau_exceed_s"] == 0.0
    assert max(abs(metrics["tau_hat_min_nm"]), abs(metrics["tau_hat_max_nm"])) <= tau_m
    assert metrics["theta_min_deg"] < -5 and metrics["theta_max_deg"] > 5  # dragged both ways


def test_exp5_reports_the_stick() -> None:
    metrics = run("exp5", "proposed")
    assert metrics["stick_peak_force_n"] > 0.0
    assert isinstance(metrics["stick_broken"], bool)


def test_exp5_torque_bound_protects_the_stick_only_with_accurate_kinematics() -> None:
    """tau_m = 2.5 N·m: with the true f_kin the cables cannot press the tip to the 3 N the stick bears
    (k/kbar tau_m - |g| leaves < 0.75 N·m at the tip); with the ideal f_kin its ~1 N·m error breaks it."""
    oracle = run("exp5", "proposed", calibration="oracle", tau_m=2.5)
    assert not oracle["stick_broken"]
    assert oracle["stick_peak_force_n"] < 3.0
    ideal = run("exp5", "proposed", calibration="none", tau_m=2.5)
    assert ideal["stick_broken"]


def test_exp3_steps_run_and_saturate() -> None:
    metrics = run("exp3", "proposed")
    assert metrics["max_abs_err_deg"] == pytest.approx(2.0, abs=0.05)  # each step is 2 deg
