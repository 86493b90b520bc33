"""The kit as the CLI and console see it: parameters, presets, live changes, snapshot, CLI run."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from cdm_console.cli import main
from cdm_console.params import ParamError
from cdm_console.registry import get_kit

KIT = get_kit("cdsm_3dof")
METRICS = {"joint_err_norm_mean", "joint_err_norm_final", "ee_path_err_mean_mm", "ee_path_err_max_mm",
           "min_tension_n", "max_tension_n", "tension_track_err_rms_n", "param_err_norm_final",
           "joint_err_norm_max_s1", "joint_err_norm_mean_s1",
           "joint_err_rise_line_s1", "mean_tension_n", "param_err_norm_initial", "param_err_norm_max",
           "varsigma_hat_final", "varsigma_hat_drift_last_s"}
TABLE_3 = {"Lambda": 5, "KD_1": 5, "KD_2": 10, "KD_3": 5, "rho": 130, "Lambda1": 1, "K_s": 3, "K_r": 2,
           "Kpi_1": 2e3, "Kpi_2": 1e5, "Kpi_3": 5e4, "Kpi_8": 9e5, "Kpi_10": 9e6, "Kpi_13": 3e4, "pi_hat0_scale": 0.9}
TABLE_4 = {"Lambda": 0.8, "KD_1": 5, "lambda_s": 0.5, "beta0": 0.01, "beta": 0.01, "eps2": 0.04, "varsigma0": 15,
           "Kpi_1": 20, "Kpi_3": 5e3, "Kpi_12": 5e5, "Kpi_13": 200}


def _defaults(controller: str) -> dict:
    return {p.name: p.default for p in KIT.declared_params("charging", controller)}


def test_presets_are_tables_3_and_4() -> None:
    t1, t2 = _defaults("theorem1"), _defaults("theorem2")
    assert all(t1[k] == v for k, v in TABLE_3.items())
    assert t1["eps1"] == 0.8  # the one deviation, explained in robot.yaml
    assert all(t2[k] == v for k, v in TABLE_4.items())


def test_every_gain_of_the_issue_is_declared_in_a_group() -> None:
    t1 = {p.name: p for p in KIT.declared_params("charging", "theorem1")}
    t2 = {p.name: p for p in KIT.declared_params("charging", "theorem2")}
    for name in ("Lambda", "KD_1", "Kpi_7", "rho", "eps1", "Lambda1", "K_s", "K_r", "T_min", "T_max"):
        assert name in t1 and t1[name].group
    for name in ("lambda_s", "beta0", "beta", "eps2"):
        assert name in t2
    assert {p.group for p in t1.values()} >= {"high level", "adaptation", "robust", "low level", "distribution"}


def test_out_of_range_and_unknown_values_are_refused() -> None:
    with pytest.raises(ParamError, match="eps1"):
        KIT.build("charging", "theorem1", overrides={"eps1": -1})
    with pytest.raises(ParamError, match="unknown parameter"):
        KIT.build("charging", "pid", overrides={"rho": 10})
    with pytest.raises(ValueError, match="unknown controller"):
        KIT.build("charging", "lqr")


def test_live_change_applies_at_the_next_tick_and_is_logged() -> None:
    sim = KIT.build("charging", "theorem1")
    sim.step()
    assert sim.set_param("rho", 50) == 50.0
    assert sim.params["rho"] == 130.0  # queued, not yet applied
    sim.step()
    assert sim.params["rho"] == 50.0 and sim.high.gains["rho"] == 50.0
    assert sim.param_changes() == [(pytest.approx(0.004), "rho", 50.0)]


def test_snapshot_draws_six_routed_cables_and_the_reference_ghost() -> None:
    sim = KIT.build("charging", "theorem2")
    for _ in range(10):
        sim.step()
    snap = sim.snapshot()
    assert len(snap.cables) == 6 and all(c.points_world_m.shape == (6, 3) for c in snap.cables)
    assert set(snap.joint_angles_rad) == {"joint1", "joint2", "joint3"} == set(snap.ghost_joint_angles_rad)
    tip = sim.desc.arm.tip_pose(sim.plant.state.q)
    assert np.allclose(snap.tip_world_m, [tip[0], 0.0, tip[1]])  # the world's x-z plane
    plotted = {s for spec in sim.plot_specs() for s in spec.signals}
    assert plotted <= set(snap.signals) and "varsigma_hat" in plotted and "param_err_norm" in plotted
    record = sim.record()
    assert len(record["t"]) == 10 and np.isclose(record["t"][-1], 0.04)


def test_cli_runs_a_short_charging_path_and_prints_the_issue_metrics() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "cdm_console.cli", "run", "--robot", "cdsm_3dof", "--experiment", "charging",
         "--controller", "theorem2", "--set", "arc_duration=1", "--set", "line_duration=0.5", "--json"],
        capture_output=True, text=True, check=True, timeout=120)
    result = json.loads(out.stdout)
    assert result["robot"] == "cdsm_3dof" and result["sim_seconds"] == pytest.approx(1.5)
    assert set(result["metrics"]) == METRICS
    assert result["params"]["arc_duration"] == 1.0


def test_drag_pulls_the_tip_through_a_spring() -> None:
    sim = KIT.build("charging", "pid")
    arm, q = sim.desc.arm, sim.plant.state.q
    tip = arm.tip_pose(q)
    sim.drag(np.array([tip[0], 0.0, tip[1] + 0.05]))  # 5 cm above the tip in the world's x-z plane
    assert np.allclose(sim.plant.external_torque, arm.tip_jacobian(q)[:2].T @ np.array([0.0, 10.0]))
    sim.drag(None)
    assert not sim.plant.external_torque.any()


def test_every_signal_is_finite_for_every_controller() -> None:
    """The console stops a run whose signals are not finite: PID has no pi_hat, Theorem 1 no bound estimate."""
    for controller in ("theorem1", "theorem2", "pid"):
        sim = KIT.build("charging", controller)
        sim.step()
        signals = sim.snapshot().signals
        assert all(np.isfinite(v) for v in signals.values()), controller
        assert {s for spec in sim.plot_specs() for s in spec.signals} <= set(signals)


def test_every_recorded_column_has_a_unit_in_the_metadata() -> None:
    sim = KIT.build("charging", "pid")
    sim.step()
    units = sim.metadata()["column_units"]
    assert set(units) == set(sim.record())
    assert units["truth.tension1"] == "N" and units["command.mu2"] == "N·m" and units["truth.q3"] == "rad"


def test_bench_times_every_controller_of_the_charging_run(capsys) -> None:
    """`cdm-console bench --robot cdsm_3dof --all-controllers`: one line per controller, a real-time
    factor each (the figure itself is a benchmark, never asserted here)."""
    assert main(["bench", "--robot", "cdsm_3dof", "--all-controllers", "--loops-only"]) == 0
    rows = [line.split() for line in capsys.readouterr().out.splitlines() if line.startswith("cdsm_3dof ")]
    rows = [row for row in rows if len(row) == 8]
    assert [row[2] for row in rows] == list(KIT.controllers)
    assert all(row[:2] == ["cdsm_3dof", "charging"] and float(row[3]) == 8.0 and float(row[5]) > 0 for row in rows)
