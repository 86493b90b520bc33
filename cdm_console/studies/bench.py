"""`cdm-console bench --study`: runs/s of a 100-run LIMS Exp 1 grid on a LocalCluster of 1 and of 2 workers.

Wall time includes the cluster's start-up. The study is written to a temporary sessions root, so the
benchmark leaves nothing behind.
"""

from __future__ import annotations

import os
import tempfile
import time

from cdm_console.studies.engine import dask_client, run_study
from cdm_console.studies.spec import Axis, StudySpec, validated

#: A 10 x 10 grid of the joint loop's gains around the paper's A = 766.6, B = 9.43.
BENCH_AXES = (Axis("A", tuple(float(a) for a in range(400, 1400, 100))),
              Axis("B", tuple(float(b) for b in range(4, 24, 2))))


def bench_study(worker_counts: tuple[int, ...] = (1, 2)) -> dict[int, float]:
    """Print and return runs/s of the 100-run grid for each worker count."""
    rates: dict[int, float] = {}
    print(f"{'workers':>7s} {'runs':>5s} {'failed':>6s} {'wall s':>8s} {'runs/s':>8s}   "
          "(LIMS exp1, 10 x 10 grid of A, B;"
          f" {os.cpu_count()} cores; wall includes the cluster start)")
    for workers in worker_counts:
        with tempfile.TemporaryDirectory() as root:
            spec = validated(StudySpec(f"bench-{workers}", "grid", "lims_elbow", "exp1", "proposed", axes=BENCH_AXES))
            start = time.perf_counter()
            with dask_client(workers=workers) as client:
                rows = run_study(spec, client, root=root)
            wall = time.perf_counter() - start
        rates[workers] = len(rows) / wall
        failed = sum(r["status"] != "ok" for r in rows)
        print(f"{workers:7d} {len(rows):5d} {failed:6d} {wall:8.1f} {rates[workers]:8.2f}", flush=True)
    if 1 in rates and len(rates) > 1:
        most = max(rates)
        print(f"speed-up with {most} workers: {rates[most] / rates[1]:.2f}x")
    return rates
