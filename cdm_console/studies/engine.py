"""Running a study on a Dask cluster: its runs, their rows, resuming and stopping.

Runs are submitted in batches (`evaluate_batch`, several runs a task, so that scheduling costs
little next to the runs) to single-threaded worker processes; rows are stored as they arrive, so an
interrupted study resumes with only its missing runs. Ctrl-C cancels the outstanding tasks and keeps
the rows. The cluster itself comes from `studies.cluster`.
"""

from __future__ import annotations

import math
import shutil
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from distributed import Client, as_completed

from cdm_console.studies.evaluate import RunBase, evaluate_batch, robot_digest, worker_name
from cdm_console.studies.points import planned_points
from cdm_console.studies.spec import StudyError, StudySpec, validated
from cdm_console.studies.store import (
    SPEC_FILE,
    flatten,
    load_rows,
    load_spec,
    save_rows,
    save_run_session,
    save_spec,
    study_dir,
)

#: Called with (row, rows done, rows planned) as each row arrives.
RowCallback = Callable[[dict[str, Any], int, int], None]
#: Least time between two rewrites of rows.parquet while rows stream in (the last one is always written).
SAVE_INTERVAL_S = 2.0
#: Most runs in one task: enough that a task's overhead is small next to its runs, few enough that
#: rows stream in and the last tasks share out evenly (a batch is also at most a quarter of a worker's share).
MAX_BATCH = 8


class StudyInterrupted(Exception):
    """Ctrl-C stopped the study; the rows that finished are stored."""


def run_base(spec: StudySpec) -> RunBase:
    """What every run of `spec` shares, with the robot file's digest as this machine has it."""
    return RunBase(spec.robot, spec.experiment, spec.controller, spec.calibration, robot_digest(spec.robot),
                   spec.sessions)


def batch_size(points: int, workers: int) -> int:
    """Runs per task for `points` runs on `workers` workers (1 to MAX_BATCH)."""
    return max(1, min(MAX_BATCH, math.ceil(points / (4 * max(workers, 1)))))


def prepare(spec: StudySpec, root: str | Path | None = None) -> dict[int, dict[str, Any]]:
    """Stored rows of an earlier start of the same study (empty for a new one); refuse a different spec,
    or a calibration that every run would fail to load."""
    if spec.calibration != "none":
        check_calibration(spec)
    folder = study_dir(spec.name, root)
    if (folder / SPEC_FILE).is_file():
        stored = validated(load_spec(spec.name, root))
        if stored.to_dict() != spec.to_dict():
            raise StudyError(f"study {spec.name!r} exists with another spec; resume it unchanged, or "
                             f"`cdm-console study rm {spec.name}` first")
        return {r["run"]: r for r in load_rows(spec.name, root)}
    return {}


def check_calibration(spec: StudySpec) -> None:
    """Build the base run once: a calibration that is unknown or not saved is one refusal, not a failed row each."""
    from cdm_console.registry import get_kit

    try:
        get_kit(spec.robot).build(spec.experiment, spec.controller, overrides=dict(spec.base),
                                  calibration=spec.calibration)
    except ValueError as exc:
        raise StudyError(f"calibration: {spec.calibration!r} cannot be used: {exc}") from None


def check_metric_names(spec: StudySpec, row: dict[str, Any]) -> None:
    """Refuse an objective or constraint naming a metric the runs do not report (known once one has run)."""
    reported = sorted(k.removeprefix("metric.") for k in row if k.startswith("metric."))
    for field, name in (("objective", spec.objective), *(("constraint", c.metric) for c in spec.constraints)):
        if name and name not in reported:
            raise StudyError(f"{field}: unknown metric {name!r}; the runs report: {', '.join(reported)}")


class Recorder:
    """Collects the study's rows and stores them as they arrive."""

    def __init__(self, spec: StudySpec, rows: dict[int, dict[str, Any]], total: int, root: str | Path | None,
                 on_row: RowCallback | None) -> None:
        self.spec, self.rows, self.total, self.root, self.on_row = spec, rows, total, root, on_row
        self._saved = 0.0
        self._named_checked = False

    def add(self, run: int, evaluated: dict[str, Any]) -> None:
        """Keep one row (its recorded session unpacked into the study), store the table (at most every
        SAVE_INTERVAL_S), tell the callback."""
        session = evaluated.pop("session", None)
        row = flatten(run, evaluated)
        if self.spec.sessions:
            row["session"] = save_run_session(self.spec.name, run, session, self.root) if session else ""
        if row["status"] == "ok" and not self._named_checked:
            check_metric_names(self.spec, row)
            self._named_checked = True
        self.rows[row["run"]] = row
        if time.monotonic() - self._saved >= SAVE_INTERVAL_S:
            self.flush()
        if self.on_row is not None:
            self.on_row(row, len(self.rows), self.total)

    def flush(self) -> None:
        """Store every row now."""
        if self.rows:
            save_rows(self.spec.name, list(self.rows.values()), self.root)
        self._saved = time.monotonic()


def evaluate_points(client: Client, spec: StudySpec, points: list[tuple[int, dict[str, Any]]],
                    recorder: Recorder, stop: threading.Event | None = None) -> list[dict[str, Any]]:
    """Run `points` on the cluster and record each row; returns their rows in the points' order.

    Ctrl-C, or `stop` being set (checked as each row arrives), cancels what is left: StudyInterrupted.
    """
    base = run_base(spec)
    size = batch_size(len(points), len(client.scheduler_info().get("workers", {})))
    batches = [points[i:i + size] for i in range(0, len(points), size)]
    futures = {client.submit(evaluate_batch, base, batch, pure=False): batch for batch in batches}
    try:
        for future in as_completed(futures):
            try:
                done = future.result()
            except Exception as exc:  # a lost worker or an unpicklable result is its runs' rows, not the end
                failed = {"status": "error", "reason": f"{type(exc).__name__}: {exc}", "wall_s": 0.0, "cpu_s": 0.0,
                          "worker": worker_name()}
                done = [(run, dict(failed)) for run, _ in futures[future]]
            for run, row in done:
                recorder.add(run, row)
            if stop is not None and stop.is_set():
                raise KeyboardInterrupt
    except KeyboardInterrupt:
        client.cancel(list(futures))
        recorder.flush()
        raise StudyInterrupted from None
    except StudyError:
        client.cancel(list(futures))
        raise
    recorder.flush()
    return [recorder.rows[run] for run, _ in points]


def run_study(spec: StudySpec, client: Client, *, root: str | Path | None = None,
              on_row: RowCallback | None = None, stop: threading.Event | None = None) -> list[dict[str, Any]]:
    """Run a validated study (resuming a stored one); returns every row, by run."""
    rows = prepare(spec, root)
    new = not rows and not (study_dir(spec.name, root) / SPEC_FILE).is_file()
    save_spec(spec, root)
    try:
        _run(spec, client, rows, root, on_row, stop)
    except StudyError:
        if new:  # a spec refused once its first run reported: leave nothing behind
            shutil.rmtree(study_dir(spec.name, root), ignore_errors=True)
        raise
    return [rows[run] for run in sorted(rows)]


def _run(spec: StudySpec, client: Client, rows: dict[int, dict[str, Any]], root: str | Path | None,
         on_row: RowCallback | None, stop: threading.Event | None) -> None:
    if spec.kind == "tune":
        from cdm_console.studies.tune import tune

        recorder = Recorder(spec, rows, spec.tuning.budget, root, on_row)
        tune(spec, lambda points: evaluate_points(client, spec, points, recorder, stop), rows)
    else:
        planned = planned_points(spec)
        recorder = Recorder(spec, rows, len(planned), root, on_row)
        evaluate_points(client, spec, [(run, values) for run, values in planned if run not in rows], recorder, stop)

