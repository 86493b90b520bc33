"""Running a simulation headless to its end: the loop every command-line run, table and study shares."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any


def run_to_end(sim: Any, on_tick: Callable[[], None] | None = None) -> float:
    """Step `sim` to its duration (or until it diverges); returns the wall time taken. Without `on_tick`,
    a simulation that offers `step_many` (many ticks in one call, e.g. compiled) is handed them all."""
    ticks = round(sim.duration_s / sim.control_dt) - round(sim.t / sim.control_dt)
    start = time.perf_counter()
    if on_tick is None and hasattr(sim, "step_many"):
        sim.step_many(ticks)
        return time.perf_counter() - start
    for _ in range(ticks):
        sim.step()
        if on_tick is not None:
            on_tick()
        if not sim.health.ok:
            break
    return time.perf_counter() - start


def first_ticks(sim: Any) -> None:
    """A tick by each way a run steps (`step_many`'s, which may be compiled, where the simulation offers it,
    then `step`): what a cold kernel cache compiles, it compiles here."""
    step_many = getattr(sim, "step_many", None)
    if step_many is not None:
        step_many(1)
    sim.step()
