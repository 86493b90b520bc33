"""`cdm-console run --experiment all --table`: every experiment the paper reports, beside its numbers."""

from __future__ import annotations

import json
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from cdm_console.claims.evaluate import print_progress
from cdm_console.claims.runs import run_metrics


def _entry(kit: Any, experiment: str) -> dict[str, Any]:
    """The experiment's description where the kit offers one (title, compared controllers)."""
    return kit.experiment(experiment) if hasattr(kit, "experiment") else {}


def table_jobs(kit: Any) -> list[tuple[str, str, dict[str, Any]]]:
    """Every (experiment, controller, variant) the robot file lists."""
    jobs = []
    for experiment in kit.experiments:
        controllers = _entry(kit, experiment).get("controllers") or kit.controllers
        for variant in kit.variants(experiment):
            jobs.extend((experiment, controller, variant) for controller in controllers)
    return jobs


def run_job(robot: str, experiment: str, controller: str, variant: dict[str, Any], calibration: str,
            robot_file: Any = None) -> dict[str, Any]:
    """Run one table cell headless (from `robot_file` where given) and return its metrics."""
    metrics = run_metrics(robot, experiment, variant, controller, calibration=calibration, robot_file=robot_file)
    return {"metrics": metrics, "health": metrics.pop("health")}


def print_tables(kit: Any, *, calibration: str = "none", as_json: bool = False, workers: int = 2) -> int:
    """Run every job (in parallel processes), then print one table per experiment."""
    jobs = table_jobs(kit)
    results: list[dict[str, Any]] = []
    with ProcessPoolExecutor(max_workers=workers) as pool:
        robot_file = getattr(kit, "robot_file", None)
        futures = [pool.submit(run_job, kit.name, e, c, v, calibration, robot_file) for e, c, v in jobs]
        for done, future in enumerate(futures, start=1):
            results.append(future.result())
            print_progress(done, len(jobs))
    rows = [
        {"experiment": e, "controller": c, "variant": v, **r, "paper": kit.paper_values(e, c, v)}
        for (e, c, v), r in zip(jobs, results, strict=True)
    ]
    if as_json:
        print(json.dumps(rows))
        return 0
    for experiment in kit.experiments:
        entry = _entry(kit, experiment)
        window = entry.get("mae_window_s")
        over = f"; *_window: over {window[0]:g}-{window[1]:g} s" if window else ""
        print(f"\n{entry.get('title', experiment)}   (calibration: {calibration}; paper values in brackets{over})")
        for row in (r for r in rows if r["experiment"] == experiment):
            variant = ", ".join(f"{k}={v:g}" for k, v in row["variant"].items()) or "-"
            cells = []
            for metric in getattr(kit, "table_metrics", None) or row["metrics"]:
                if metric in row["metrics"] and isinstance(row["metrics"][metric], (bool, int, float)):
                    value = row["metrics"][metric]
                    paper = row["paper"].get(metric)
                    text = f"{value:.4g}" if isinstance(value, float) else str(value)
                    cells.append(f"{metric}={text}" + (f" [{paper:g}]" if paper is not None else ""))
            print(f"  {row['controller']:11s} {variant:22s} " + "  ".join(cells))
            if row["health"] != "ok":
                print(f"  {'':11s} STOPPED: {row['health']}")
    return 0
