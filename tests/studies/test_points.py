"""What a study runs: grid order, Monte-Carlo draws from each robot's declared uncertainty, tuning's asks."""

from __future__ import annotations

import pytest

from cdm_console.registry import KITS, get_kit
from cdm_console.studies.engine import check_metric_names, run_base
from cdm_console.studies.evaluate import RunBase, evaluate, robot_digest
from cdm_console.studies.points import planned_points
from cdm_console.studies.spec import Axis, Constraint, StudyError, StudySpec, Tuning, parse_axis, validated
from cdm_console.studies.store import flatten
from cdm_console.studies.tune import tune
from cdm_console.studies.uncertainty import load_uncertainty


def test_axis_forms() -> None:
    assert parse_axis("tau_m=2:8:4") == ("tau_m", [2.0, 4.0, 6.0, 8.0])
    assert parse_axis("L=log:10:1000:3") == ("L", pytest.approx([10.0, 100.0, 1000.0]))
    assert parse_axis("trajectory=sine,hold") == ("trajectory", ["sine", "hold"])


def test_grid_is_row_major_over_the_axes() -> None:
    spec = validated(StudySpec("g", "grid", "lims_elbow", "exp2", "proposed", base={"load_kg": 0.0},
                               axes=(Axis("tau_m", (3, 5)), Axis("kbar", ("30", "60", "90")))))
    points = planned_points(spec)
    assert [p[0] for p in points] == list(range(6))
    assert points[1][1] == {"load_kg": 0.0, "tau_m": 3.0, "kbar": 60.0}
    assert points[3][1]["tau_m"] == 5.0 and points[3][1]["kbar"] == 30.0


@pytest.mark.parametrize("robot", sorted(KITS))  # the shipped robots (each ships its uncertainty file)
def test_every_robot_declares_draws_of_its_own_parameters(robot: str) -> None:
    kit = get_kit(robot)
    spec = validated(StudySpec("m", "mc", robot, kit.default_experiment, kit.default_controller, draws=3, seed=7))
    points = planned_points(spec)
    assert points[0] == (0, {})  # run 0: the nominal run
    drawn = [u.name for u in load_uncertainty(kit).drawn]
    assert drawn and all(u.source for u in load_uncertainty(kit).drawn)
    for name in drawn:
        values = [p[1][name] for p in points[1:]]
        assert len(set(values)) == 3  # three different draws
    assert planned_points(spec) == points  # the same seed draws the same values
    other = planned_points(validated(StudySpec(**{**spec.__dict__, "seed": 8})))
    assert other[1] != points[1]


def test_tuning_asks_do_not_depend_on_how_a_batch_is_run() -> None:
    """The same spec asks the same points and finds the same best, whatever order a batch's runs finish in."""
    spec = validated(StudySpec("t", "tune", "lims_elbow", "exp2", "proposed", objective="mae_deg",
                               constraints=(), tuning=Tuning({"A": (300.0, 1500.0), "B": (2.0, 20.0)}, 4, 2), seed=3))

    def runner(rows: dict, reverse: bool):
        def run_batch(points: list) -> None:
            for run, values in sorted(points, reverse=reverse):
                rows[run] = flatten(run, evaluate(run_base(spec), values))
        return run_batch

    first: dict = {}
    second: dict = {}
    tune(spec, runner(first, False), first)
    tune(spec, runner(second, True), second)
    assert first[0]["param.A"] == 766.6 and first[0]["param.B"] == 9.43  # run 0: the paper's gains
    assert [(r["param.A"], r["metric.mae_deg"]) for _, r in sorted(first.items())] == \
           [(r["param.A"], r["metric.mae_deg"]) for _, r in sorted(second.items())]


def test_unknown_metric_is_refused_once_a_run_reports() -> None:
    spec = StudySpec("s", "grid", "lims_elbow", "exp2", "proposed", objective="mae_degs",
                     constraints=(Constraint.parse("tau_exceed_s == 0"),))
    row = {"run": 0, "status": "ok", "metric.mae_deg": 0.1, "metric.tau_exceed_s": 0.0}
    with pytest.raises(StudyError, match=r"^objective: unknown metric 'mae_degs'; the runs report: mae_deg, tau_"):
        check_metric_names(spec, row)
    check_metric_names(StudySpec(**{**spec.__dict__, "objective": "mae_deg"}), row)


def test_a_point_breaking_a_declared_relation_is_an_invalid_row() -> None:
    row = evaluate(RunBase("cdsm_3dof", "charging", "theorem1"), {"T_min": 400.0, "T_max": 300.0})
    assert row["status"] == "invalid" and row["reason"] == "T_min = 400 N, T_max = 300 N: expected T_min < T_max"



def test_a_row_has_every_metric_a_claim_reads() -> None:
    """A study's metrics are the claims ledger's own (run_metrics), so a study can rank by any metric a claim checks."""
    from cdm_console.claims.runs import run_metrics

    row = evaluate(RunBase("lims_elbow", "exp2", "proposed"), {"tau_m": 5.0})
    assert row["status"] == "ok" and row["metrics"] == run_metrics("lims_elbow", "exp2", {"tau_m": 5.0}, "proposed")


def test_a_worker_with_another_robot_file_refuses_the_run() -> None:
    """Rows are a function of the robot file's contents: a worker whose file differs says so instead of running."""
    row = evaluate(RunBase("lims_elbow", "exp2", "proposed", robot_digest="0" * 64), {})
    assert row["status"] == "error" and "robot file" in row["reason"] and not row["metrics"]
    assert evaluate(RunBase("lims_elbow", "exp2", "proposed", robot_digest=robot_digest("lims_elbow")),
                    {"K2": 0.0})["status"] == "diverged"
