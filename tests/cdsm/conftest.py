"""Shared fixtures for the 3-DOF CDSM tests: the robot file, the path, and whole runs (cached)."""

from __future__ import annotations

from functools import cache
from typing import Any

import numpy as np
import pytest

from cdm_console.control.cdsm.trajectory import ChargingPath, JointReference
from cdm_console.model.cdsm.description import CdsmDescription, load_description
from cdm_console.sim.cdsm.simulation import CdsmSimulation


@pytest.fixture(scope="session")
def desc() -> CdsmDescription:
    return load_description()


def charging_path(desc: CdsmDescription) -> ChargingPath:
    p = desc.path
    return ChargingPath((p["centre_x"], p["centre_y"]), p["radius"], p["central_angle"], p["phi0"], p["phi1"],
                        p["arc_duration"], p["line_length"], p["line_duration"])


@pytest.fixture(scope="session")
def path(desc: CdsmDescription) -> ChargingPath:
    return charging_path(desc)


@pytest.fixture(scope="session")
def reference(desc: CdsmDescription, path: ChargingPath) -> JointReference:
    return JointReference(path, desc.arm)


@pytest.fixture(scope="session")
def path_configurations(reference: JointReference, path: ChargingPath) -> np.ndarray:
    """Joint angles along the charging path, every 50 ms, plus the start with its 0.15 rad offset."""
    qs = [reference.at(t)[0] for t in np.arange(0.0, path.duration_s + 1e-9, 0.05)]
    return np.array([*qs, qs[0] + 0.15])


@cache
def finished_run(controller: str, **overrides: Any) -> CdsmSimulation:
    """A charging run stepped to its end (cached per controller and overrides within the session); the compiled
    tick where it applies, which test_compiled_tick.py holds to the Python tick's every bit."""
    sim = CdsmSimulation(controller, dict(overrides))
    sim.step_many(round(sim.duration_s / sim.control_dt))
    assert sim.health.ok, sim.health.reason
    return sim
