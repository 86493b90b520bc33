"""Shared fixtures for the LIMS elbow tests."""

from __future__ import annotations

from pathlib import Path

import pytest

from cdm_console.kits.lims_elbow import KIT
from cdm_console.model.lims.description import LimsDescription, load_lims_description

ROBOT_FILE = Path(__file__).resolve().parents[2] / "robots" / "lims_elbow" / "robot.yaml"
README = Path(__file__).resolve().parents[2] / "README.md"


@pytest.fixture(scope="session")
def description() -> LimsDescription:
    """The shipped LIMS elbow robot file, loaded."""
    return load_lims_description(ROBOT_FILE)


def run(experiment: str, controller: str, calibration: str = "none", **overrides: object) -> dict:
    """Run a LIMS experiment to its end and return its metrics."""
    sim = KIT.build(experiment, controller, overrides=overrides, calibration=calibration)
    for _ in range(round(sim.duration_s / sim.control_dt)):
        sim.step()
    assert sim.health.ok, sim.health.reason
    return sim.metrics()
