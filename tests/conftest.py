"""Suite-wide set-up: compile (or load) every robot's numba kernels once, before any test starts.

On a fresh clone the numba cache is cold, and the first test to build a run would pay the whole
compile (tens of seconds on a loaded 2-core machine) inside its own timeouts; a browser test's
page would then wait on a server busy compiling. Warming here makes every test's timing
independent of the order tests run in.
"""

from __future__ import annotations

import pytest


def pytest_sessionstart(session: pytest.Session) -> None:
    """Build each robot's default experiment with every controller and take a tick both ways."""
    from cdm_console.registry import get_kit, robot_names

    for robot in robot_names():
        kit = get_kit(robot)
        for controller in kit.controllers:
            sim = kit.build(kit.default_experiment, controller)
            sim.step()
            if hasattr(sim, "step_many"):
                sim.step_many(2)
