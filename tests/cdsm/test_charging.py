"""The EV-charging experiment of Sec. 6.2 end to end, for the three controllers."""

from __future__ import annotations

import math

import numpy as np

from .conftest import finished_run
from .test_kit import METRICS


def _window_error(sim, start: float, stop: float) -> float:
    """Mean |q_d - q| over start < t <= stop."""
    rec = sim.record()
    t = rec["t"]
    err = np.linalg.norm([rec[f"reference.q{j}"] - rec[f"truth.q{j}"] for j in (1, 2, 3)], axis=0)
    return float(err[(t > start) & (t <= stop)].mean())


def test_every_controller_reports_the_issue_metrics() -> None:
    for controller in ("theorem1", "theorem2", "pid"):
        metrics = finished_run(controller).metrics()
        assert set(metrics) == METRICS
        adaptive = controller != "pid"
        assert (metrics["param_err_norm_final"] is not None) == adaptive
        assert all(math.isfinite(v) for v in metrics.values() if v is not None)
        # the run starts 0.15 rad off on every joint and ends near the plug-in position
        assert metrics["joint_err_norm_final"] < 0.05 < math.sqrt(3) * 0.15


def test_cable_tensions_stay_positive_for_both_theorems() -> None:
    for controller in ("theorem1", "theorem2"):
        sim = finished_run(controller)
        rec = sim.record()
        assert rec["truth.segment_tension_min"].min() > 0.0
        assert sim.metrics()["min_tension_n"] > 10.0


def _path_error_mm(sim, start: float, stop: float = math.inf) -> float:
    """Mean end-effector path error (mm) over start < t <= stop."""
    rec = sim.record()
    t = rec["t"]
    return float(1e3 * rec["truth.path_error_m"][(t > start) & (t <= stop)].mean())


def test_both_theorems_beat_the_pid_on_the_path_error() -> None:
    """Sec. 6.2.4 against the pole-placement PID (pid_tuning.py, not tuned on this metric).

    Mean path error: Theorem 1 3.2 mm < Theorem 2 9.0 mm < PID 9.4 mm; maximum: 55 mm (the 0.15 rad
    start offset) for both theorems, 116 mm for the PID. Each controller starts from its own initial
    state: the theorems know 0.9 g through pi_hat(0), the model-free PID knows none, so the arm sags
    for 0.4 s until the integral has built the holding torque. Theorem 2's margin is thin: on its
    sliding surface q_tilde decays as exp(-Lambda t) whatever K_D and vs_hat are (16), and Table 4's
    Lambda = 0.8 is a 1.25 s time constant. Once its integral holds g, the PID tracks the smooth path
    better than both (the adaptive laws keep pi_hat ~10 % off, as the paper's Fig. 9 and 14 show)."""
    mean, peak = "ee_path_err_mean_mm", "ee_path_err_max_mm"
    for step in (1.0, 0.5):  # ms: the plant step and its half
        pid, t1, t2 = (finished_run(c, plant_step=step) for c in ("pid", "theorem1", "theorem2"))
        assert t1.metrics()[mean] < t2.metrics()[mean] < pid.metrics()[mean]
        for sim in (t1, t2):  # the theorems' maximum is the start offset, not a tracking figure
            assert sim.metrics()[peak] < 1.05 * 1e3 * sim.record()["truth.path_error_m"][0]
            assert sim.metrics()[peak] < 0.6 * pid.metrics()[peak]
    pid, t1, t2 = finished_run("pid"), finished_run("theorem1"), finished_run("theorem2")
    assert min(_path_error_mm(t1, 3.0), _path_error_mm(t2, 3.0)) > 1.2 * _path_error_mm(pid, 3.0)
    rec = t2.record()
    err = np.linalg.norm([rec[f"reference.q{j}"] - rec[f"truth.q{j}"] for j in (1, 2, 3)], axis=0)
    at = {s: err[np.searchsorted(rec["t"], s)] for s in (1.0, 2.0)}
    assert math.isclose(at[2.0] / at[1.0], math.exp(-0.8), rel_tol=0.1)


def test_a_pid_preloaded_with_gravity_beats_theorem2() -> None:
    """The comparison hinges on how the PID starts: preloaded with the nominal g(q(0))
    (pid_start = holding) it tracks from t = 0 and only Theorem 1 beats it (3.2 < 5.5 < 9.0 mm)."""
    held = finished_run("pid", pid_start="holding").metrics()["ee_path_err_mean_mm"]
    assert finished_run("theorem1").metrics()["ee_path_err_mean_mm"] < held
    assert held < finished_run("theorem2").metrics()["ee_path_err_mean_mm"]


def test_adaptive_parameters_move_but_do_not_converge() -> None:
    """Sec. 6.2.2: |pi_tilde| stays at a non-null value (0.1 |pi| at the start)."""
    for controller in ("theorem1", "theorem2"):
        rec = finished_run(controller).record()
        err = rec["truth.param_err_norm"]
        assert err[-1] != err[0] and 0.5 * err[0] < err[-1] < 1.5 * err[0]


def test_theorem2_loses_the_line_start() -> None:
    """Sec. 6.2.3: at 5-6 s (the line starts at P1, the acceleration jumps) Theorem 2's error grows,
    Theorem 1's does not. With the paper's L = e^(+mu phi) (eq. A2) in the controller the joint error
    says so: joints 2 and 3 reverse at P1, the capstan friction flips and the controller does not see
    it; Theorem 1's fixed rho covers the step, Theorem 2's adaptive bound, leaked down, does not.
    With the sliding direction in J_hat (the default) the bump is in the path error only (Theorem 2's
    doubles, Theorem 1's +9 %): its joint error is still decaying from the start offset as
    exp(-0.8 t), 55 % per second, which hides the bump in joint space."""
    t1, t2 = finished_run("theorem1", capstan_model="paid_out"), finished_run("theorem2", capstan_model="paid_out")
    assert _window_error(t2, 5.0, 6.0) > 1.1 * _window_error(t2, 4.0, 5.0)
    assert _window_error(t1, 5.0, 6.0) < 1.05 * _window_error(t1, 4.0, 5.0)
    t1, t2 = finished_run("theorem1"), finished_run("theorem2")
    assert _path_error_mm(t2, 5.0, 6.0) > 1.5 * _path_error_mm(t2, 4.0, 5.0)
    assert _path_error_mm(t1, 5.0, 6.0) < 1.2 * _path_error_mm(t1, 4.0, 5.0)
    assert _window_error(t2, 5.0, 6.0) < _window_error(t2, 4.0, 5.0)
    assert _window_error(t1, 5.0, 6.0) < 1.2 * _window_error(t1, 4.0, 5.0)


def test_runs_are_deterministic() -> None:
    again = finished_run("pid", plant_step=1.0).metrics()  # same values, a separate run
    assert again == finished_run("pid").metrics()


def test_boundary_layers_at_the_4_ms_tick() -> None:
    """The one deviation from Table 3: with eps1 = 0.04 the layer gain rho/eps1 = 3250 N·m·s/rad
    makes the sampled loop chatter, the desired tensions jumping between the bounds. Table 4's eps2
    is kept (robot.yaml says why)."""

    def demand_chatter(sim) -> float:
        rec = sim.record()
        late = rec["t"] > 1.0
        return float(np.sqrt(np.mean([(rec[f"command.tension_d{i}"] - rec[f"truth.tension{i}"])[late] ** 2
                                      for i in range(1, 7)])))

    paper, preset = finished_run("theorem1", eps1=0.04), finished_run("theorem1")
    assert demand_chatter(paper) > 100.0  # N
    assert demand_chatter(preset) < 5.0
    assert (1 - paper.record()["status.feasible"]).sum() > 500  # ticks where eq. (17) hit the bounds
    # Table 4's eps2 chatters too (layer eps2/vs = 2.7 mrad/s) but within the bounds; Theorem 1's
    # chatter-free layer gain rho/eps1 = 162 N·m·s/rad (eps2 = 15^2/162) stops it and tracks worse
    table4, smooth = finished_run("theorem2"), finished_run("theorem2", eps2=1.385)
    assert demand_chatter(table4) > 50.0 > 5.0 > demand_chatter(smooth)
    assert table4.record()["status.feasible"].all()
    assert smooth.metrics()["ee_path_err_mean_mm"] > table4.metrics()["ee_path_err_mean_mm"]


def test_the_readme_reports_the_charging_claims_as_they_run() -> None:
    """The ledger's claims judged on the cached runs; the README must say the same."""
    from pathlib import Path

    from cdm_console.claims.cli import robot_claims
    from cdm_console.claims.evaluate import judge, needed_runs
    from cdm_console.claims.readme import stale

    claims = robot_claims("cdsm_3dof")
    metrics = {}
    for run_ref in needed_runs(claims):
        sim = finished_run(run_ref.controller, **run_ref.overrides)
        metrics[run_ref] = {**sim.metrics(), "health": "ok"}
    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    # the charging runs move by up to 0.9 % (1.4e-4 absolute on a rise that is round-off) between
    # BLAS kernels (tests/golden/test_golden.py); the README is stale only beyond that, or in a verdict
    assert stale(readme, [judge(claim, metrics) for claim in claims], tolerance=(3e-2, 1e-3)) == [], \
        "README is stale: run cdm-console claims --write-readme README.md"
