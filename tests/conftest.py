"""Suite-wide set-up: a derived store of the session's own, then compile (or load) every robot's numba
kernels once, before any test starts.

The derived store (identified rigid bodies, validated robot files) lives in a temporary folder unless
$CDM_CONSOLE_CACHE names one, so the suite's many edited robot files never land in the user's cache.

On a fresh clone the numba cache is cold, and the first test to build a run would pay the whole
compile (tens of seconds on a loaded 2-core machine) inside its own timeouts; a browser test's
page would then wait on a server busy compiling. Warming here makes every test's timing
independent of the order tests run in.
"""

from __future__ import annotations

import os
import shutil
import tempfile

import pytest

from cdm_console.model.derived_store import CACHE_ENV

_OWN_STORE: list[str] = []


def pytest_sessionstart(session: pytest.Session) -> None:
    """Point the derived store at a folder of this session; build each robot's default experiment with every
    controller and take a tick both ways."""
    from cdm_console.registry import get_kit, robot_names

    if not os.environ.get(CACHE_ENV):
        _OWN_STORE.append(tempfile.mkdtemp(prefix="cdm-console-derived-"))
        os.environ[CACHE_ENV] = _OWN_STORE[0]

    for robot in robot_names():
        kit = get_kit(robot)
        for controller in kit.controllers:
            sim = kit.build(kit.default_experiment, controller)
            sim.step()
            if hasattr(sim, "step_many"):
                sim.step_many(2)


def pytest_sessionfinish(session: pytest.Session) -> None:
    """Remove the session's own derived store."""
    for folder in _OWN_STORE:
        shutil.rmtree(folder, ignore_errors=True)
