"""Run a ledger: every named run once (in parallel processes, with a progress bar), then every check."""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable, Mapping
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from typing import Any

from cdm_console.claims.expression import MetricRef, RunRef, is_number
from cdm_console.claims.ledger import Claim, ClaimsError
from cdm_console.claims.runs import run_metrics


@dataclass(frozen=True)
class ClaimResult:
    """A claim checked: holds or not, the sim's numbers it read, and the paper's number."""

    claim: Claim
    holds: bool
    numbers: dict[str, Any]
    """Every metric the claim reads, by its label."""
    value: Any = None
    problem: str | None = None
    """Why the check could not be evaluated (a run stopped, a metric missing), else None."""

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready form (for `cdm-console claims --json`)."""
        c = self.claim
        return {"id": c.id, "claim": c.claim, "where": c.where, "check": c.check.text, "holds": self.holds,
                "value": self.value, "paper": c.paper, "numbers": self.numbers, "problem": self.problem,
                "why": c.why}


def check_against(claims: Iterable[Claim], kit: Any, where: str) -> None:
    """Refuse claims naming an experiment or controller the robot does not have (one line)."""
    for claim in claims:
        for run in claim.runs:
            if run.experiment not in kit.experiments:
                raise ClaimsError(f"{where}: claim {claim.id}: unknown experiment {run.experiment!r}; "
                                  f"available: {', '.join(kit.experiments)}")
            if run.controller not in kit.controllers:
                raise ClaimsError(f"{where}: claim {claim.id}: unknown controller {run.controller!r}; "
                                  f"available: {', '.join(kit.controllers)}")


def needed_runs(claims: Iterable[Claim]) -> list[RunRef]:
    """Every distinct run the claims need, in order of first mention."""
    return list(dict.fromkeys(run for claim in claims for run in claim.runs))


def run_all(robot: str, runs: list[RunRef], *, workers: int = 2,
            progress: Callable[[int, int], None] | None = None) -> dict[RunRef, dict[str, Any]]:
    """Metrics of every run, computed in `workers` processes (1: in this process)."""
    results: dict[RunRef, dict[str, Any]] = {}
    if workers <= 1:
        for done, run in enumerate(runs, start=1):
            results[run] = _run(robot, run)
            if progress:
                progress(done, len(runs))
        return results
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = {run: pool.submit(_run, robot, run) for run in runs}
        for done, (run, future) in enumerate(futures.items(), start=1):
            results[run] = future.result()
            if progress:
                progress(done, len(runs))
    return results


def _run(robot: str, run: RunRef) -> dict[str, Any]:
    return run_metrics(robot, run.experiment, run.overrides, run.controller, calibration=run.calibration)


def judge(claim: Claim, metrics: Mapping[RunRef, Mapping[str, Any]]) -> ClaimResult:
    """Evaluate one claim on the runs' metrics; a stopped run or a missing metric fails it, saying so."""
    numbers: dict[str, Any] = {}
    values: dict[MetricRef, Any] = {}
    problem = None
    for ref in claim.refs:
        run = metrics[ref.run]
        value = run.get(ref.metric)
        numbers[ref.label()] = value
        values[ref] = value
        if run.get("health", "ok") != "ok":
            problem = f"{ref.run.label()} stopped: {run['health']}"
        elif ref.metric not in run:
            available = ", ".join(k for k in run if k != "health")
            problem = f"{ref.run.label()} has no metric {ref.metric!r}; it has: {available}"
        elif not (is_number(value) or isinstance(value, bool)):
            problem = f"{ref.label()} is {value!r}, not a number"
    if problem:
        return ClaimResult(claim, False, numbers, problem=problem)
    shown = claim.value.evaluate(values) if claim.value is not None else None
    names = {"value": shown, "paper": claim.paper}
    return ClaimResult(claim, bool(claim.check.evaluate(values, names)), numbers, value=shown)


def print_progress(done: int, total: int) -> None:
    """A one-line progress bar on stderr."""
    bar = "#" * (30 * done // total)
    print(f"\r[{bar:30s}] {done}/{total} runs", end="\n" if done == total else "", file=sys.stderr, flush=True)


def run_of(experiment: str, controller: str, variant: Mapping[str, Any]) -> RunRef:
    """The `RunRef` of a run the console (or anyone) ran with these values."""
    return RunRef(experiment, controller, tuple(sorted(variant.items())))


def judge_known(claim: Claim, known: Mapping[RunRef, Mapping[str, Any]]) -> ClaimResult | list[RunRef]:
    """The claim judged on the runs known so far, or the runs it still needs."""
    missing = [run for run in claim.runs if run not in known]
    return missing if missing else judge(claim, known)
