"""Tuning: minimise a metric over chosen gains, subject to constraints on other metrics, in a fixed budget.

Optuna's TPE sampler, driven by ask/tell: it takes an exact budget of runs, handles constraints
natively (a run's constraint violations steer it away, infeasible runs never count as best), and
asks for a batch of points at a time so the batch runs in parallel on the cluster. The batch size
is fixed by the spec and results are told in run order, so the sequence of points depends only
on the spec and its seed, never on the number of workers. Resuming replays the asks: finished
runs are told from their stored rows and only the missing ones run. Run 0 is the base run's
own gains (the paper's, from the robot file) where they lie in the tuned ranges.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import optuna

from cdm_console.studies.spec import StudySpec, declared_set

#: Runs a list of (run, values) on the cluster; their rows land in the rows dict passed to `tune`.
BatchRunner = Callable[[list[tuple[int, dict[str, Any]]]], Any]


def tune(spec: StudySpec, run_batch: BatchRunner, rows: dict[int, dict[str, Any]]) -> optuna.Study:
    """Run the tuning study to its budget; returns the Optuna study (its trials mirror the rows)."""
    assert spec.tuning is not None
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(direction="minimize", sampler=optuna.samplers.TPESampler(seed=spec.seed))
    distributions = {name: optuna.distributions.FloatDistribution(low, high)
                     for name, (low, high) in spec.tuning.gains.items()}
    defaults = {**declared_set(spec).as_dict(), **spec.base}
    reference = {name: defaults[name] for name in distributions}
    if all(low <= reference[name] <= high for name, (low, high) in spec.tuning.gains.items()):
        study.enqueue_trial(reference)  # run 0: the base run's (the paper's) gains, the mark to beat
    done = 0
    while done < spec.tuning.budget:
        trials = [study.ask(distributions) for _ in range(min(spec.tuning.batch, spec.tuning.budget - done))]
        points = [(done + k, {**spec.base, **trial.params}) for k, trial in enumerate(trials)]
        missing = [p for p in points if p[0] not in rows]
        if missing:
            run_batch(missing)
        for (run, _), trial in zip(points, trials, strict=True):
            _tell(study, trial, rows[run], spec)
        done += len(trials)
    return study


def objective_value(spec: StudySpec, row: dict[str, Any]) -> float:
    """The row's objective, or nan where the run failed or did not report it."""
    value = row.get(f"metric.{spec.objective}") if row.get("status") == "ok" else None
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else math.nan


def violations(spec: StudySpec, row: dict[str, Any]) -> list[float]:
    """How far the row is from each constraint (0 where it holds)."""
    metrics = {k.removeprefix("metric."): v for k, v in row.items() if k.startswith("metric.")}
    return [c.violation(metrics) for c in spec.constraints]


def _tell(study: optuna.Study, trial: optuna.Trial, row: dict[str, Any], spec: StudySpec) -> None:
    value = objective_value(spec, row)
    if not math.isfinite(value):
        study.tell(trial, state=optuna.trial.TrialState.FAIL)
        return
    for constraint, violation in zip(spec.constraints, violations(spec, row), strict=True):
        trial.set_constraint(str(constraint), min(violation, 1e300))
    study.tell(trial, value)
