"""`cdm-console bench --study`: a 100-run LIMS Exp 1 grid on a LocalCluster of 1 and of 2 workers.

For each worker count it prints the cluster's start-up (worker processes, with this process warming
the numba cache meanwhile), the runs' phase, the whole wall time (start-up and shutdown included),
runs/s once the cluster is up and over the whole wall time, the CPU seconds each run took in its
worker and this process's (the client's and the scheduler's) CPU seconds per run, which other
processes' load does not inflate. The load average is printed before and after: numbers
taken on a busy machine are not comparable with a quiet one's. The study is written to a temporary
sessions root, so the benchmark leaves nothing behind.
"""

from __future__ import annotations

import os
import tempfile
import time
from dataclasses import dataclass

from cdm_console.studies.cluster import dask_client
from cdm_console.studies.engine import run_study
from cdm_console.studies.spec import Axis, StudySpec, validated

#: A 10 x 10 grid of the joint loop's gains around the paper's A = 766.6, B = 9.43.
BENCH_AXES = (Axis("A", tuple(float(a) for a in range(400, 1400, 100))),
              Axis("B", tuple(float(b) for b in range(4, 24, 2))))


@dataclass(frozen=True)
class Timing:
    """One worker count's measurement (seconds)."""

    runs: int
    failed: int
    start_s: float
    runs_s: float
    wall_s: float
    cpu_per_run_s: float
    """CPU time of one run, in its worker."""
    here_per_run_s: float
    """CPU time of this process (the client and the LocalCluster's scheduler) during the runs, per run."""

    @property
    def rate(self) -> float:
        """Runs per second once the cluster is up."""
        return self.runs / self.runs_s

    @property
    def overall_rate(self) -> float:
        """Runs per second over the whole wall time (start-up and shutdown included)."""
        return self.runs / self.wall_s


def _load() -> str:
    return ", ".join(f"{v:.2f}" for v in os.getloadavg())


def time_study(workers: int) -> Timing:
    """Run the 100-run grid on a fresh LocalCluster of `workers` workers."""
    with tempfile.TemporaryDirectory() as root:
        spec = validated(StudySpec(f"bench-{workers}", "grid", "lims_elbow", "exp1", "proposed", axes=BENCH_AXES))
        start = time.perf_counter()
        with dask_client(workers=workers, warm=spec, fork=True) as client:
            up, here = time.perf_counter(), time.process_time()
            rows = run_study(spec, client, root=root)
            done, here = time.perf_counter(), time.process_time() - here
        wall = time.perf_counter() - start
    cpu = sum(r["cpu_s"] for r in rows) / max(len(rows), 1)
    return Timing(len(rows), sum(r["status"] != "ok" for r in rows), up - start, done - up, wall, cpu,
                  here / max(len(rows), 1))


def bench_study(worker_counts: tuple[int, ...] = (2, 1)) -> dict[int, Timing]:
    """Print and return the grid's timings for each worker count (the most workers first: the first measurement
    also pays for reading the libraries from disk, so the speed-up is not flattered)."""
    print(f"study bench: LIMS exp1 (proposed), 10 x 10 grid of A, B; {os.cpu_count()} cores; "
          f"load average before: {_load()}")
    print(f"{'workers':>7s} {'runs':>5s} {'failed':>6s} {'start s':>8s} {'runs s':>7s} {'wall s':>7s} "
          f"{'runs/s':>7s} {'runs/s all':>10s} {'CPU s/run':>10s} {'here s/run':>10s}")
    timings: dict[int, Timing] = {}
    for workers in worker_counts:
        t = timings[workers] = time_study(workers)
        print(f"{workers:7d} {t.runs:5d} {t.failed:6d} {t.start_s:8.1f} {t.runs_s:7.1f} {t.wall_s:7.1f} "
              f"{t.rate:7.2f} {t.overall_rate:10.2f} {t.cpu_per_run_s:10.3f} {t.here_per_run_s:10.4f}", flush=True)
    print("runs/s: once the cluster is up; runs/s all: over the whole wall time (start-up and shutdown included); "
          "CPU s/run: in the workers; here s/run: this process's (client and scheduler) CPU per run")
    if 1 in timings and len(timings) > 1:
        most = max(timings)
        print(f"speed-up with {most} workers: {timings[most].rate / timings[1].rate:.2f}x runs/s once up, "
              f"{timings[most].overall_rate / timings[1].overall_rate:.2f}x over the whole wall time")
    print(f"load average after: {_load()} (other processes' load slows the wall times; CPU s/run is unaffected)")
    return timings
