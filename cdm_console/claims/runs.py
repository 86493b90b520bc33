"""The metrics of one named run: the unit of work of the claims ledger (and of studies).

`run_metrics` is pure: it builds the run from its arguments alone (no module state), steps it to
its end and returns its metrics, so it can run in a worker process or a Dask worker. Studies build
their runs from a kit each worker keeps, and read the same numbers with `finished_metrics`.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from cdm_console.registry import get_kit
from cdm_console.sim.runner import run_to_end


def run_metrics(robot: str, experiment: str, variant: dict[str, Any], controller: str, *,
                calibration: str = "none", robot_file: Path | None = None) -> dict[str, Any]:
    """Metrics of (robot, experiment, variant, controller) run to its end, plus `health` ('ok' or why it stopped)."""
    kit = get_kit(robot)
    if robot_file is not None:
        kit = kit.with_robot_file(robot_file)
    return finished_metrics(kit.build(experiment, controller, overrides=dict(variant), calibration=calibration))


def finished_metrics(sim: Any, on_tick: Callable[[], None] | None = None) -> dict[str, Any]:
    """Step a built run to its end (calling `on_tick` each tick, e.g. a session recorder); its metrics and health."""
    run_to_end(sim, on_tick=on_tick)
    return {**sim.metrics(), "health": sim.health.reason or "ok"}
