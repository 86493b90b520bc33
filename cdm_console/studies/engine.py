"""Running a study on Dask: a LocalCluster by default, an existing scheduler with `--scheduler`.

Each run is `evaluate(...)` submitted as a task; rows are stored as they arrive, so an interrupted
study resumes with only its missing runs. Ctrl-C cancels the outstanding tasks and keeps the rows.
"""

from __future__ import annotations

import logging
import os
import shutil
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import dask
from distributed import Client, LocalCluster, as_completed

from cdm_console.studies.evaluate import evaluate, worker_name
from cdm_console.studies.points import planned_points
from cdm_console.studies.spec import StudyError, StudySpec, validated
from cdm_console.studies.store import SPEC_FILE, flatten, load_rows, load_spec, save_rows, save_spec, study_dir

#: Called with (row, rows done, rows planned) as each row arrives.
RowCallback = Callable[[dict[str, Any], int, int], None]
#: Least time between two rewrites of rows.parquet while rows stream in (the last one is always written).
SAVE_INTERVAL_S = 0.5


class StudyInterrupted(Exception):
    """Ctrl-C stopped the study; the rows that finished are stored."""


@contextmanager
def dask_client(scheduler: str | None = None, workers: int | None = None) -> Iterator[Client]:
    """A client of `scheduler`, or of a LocalCluster of `workers` single-threaded processes (default: one a core)."""
    if scheduler:
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError, ValueError) as exc:
            first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise StudyError(f"--scheduler {scheduler}: cannot reach a Dask scheduler ({first})") from None
        with client:
            yield client
        return
    n = workers or os.cpu_count() or 1
    # worker processes start slowly on a loaded machine: give their handshakes minutes, not seconds;
    # the cluster's own logs stay quiet (a cancelled task or a closing heartbeat is not the user's error)
    with dask.config.set({"distributed.comm.timeouts.connect": "180s", "distributed.comm.timeouts.tcp": "180s"}), \
            LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                         silence_logs=logging.CRITICAL) as cluster, Client(cluster, timeout="180s") as client:
        yield client


def prepare(spec: StudySpec, root: str | Path | None = None) -> dict[int, dict[str, Any]]:
    """Stored rows of an earlier start of the same study (empty for a new one); refuse a different spec."""
    folder = study_dir(spec.name, root)
    if (folder / SPEC_FILE).is_file():
        stored = validated(load_spec(spec.name, root))
        if stored.to_dict() != spec.to_dict():
            raise StudyError(f"study {spec.name!r} exists with another spec; resume it unchanged, or "
                             f"`cdm-console study rm {spec.name}` first")
        return {r["run"]: r for r in load_rows(spec.name, root)}
    return {}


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

    def add(self, row: dict[str, Any]) -> None:
        """Keep one flat row, store the table (at most every SAVE_INTERVAL_S), tell the callback."""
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
    futures = {client.submit(evaluate, spec.robot, spec.experiment, spec.controller, spec.calibration, values,
                             pure=False): run for run, values in points}
    try:
        for future in as_completed(futures):
            run = futures[future]
            try:
                row = future.result()
            except Exception as exc:  # a lost worker or an unpicklable result is that run's row, not the end
                row = {"status": "error", "reason": f"{type(exc).__name__}: {exc}", "wall_s": 0.0,
                       "worker": worker_name()}
            recorder.add(flatten(run, row))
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

