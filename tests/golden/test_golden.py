"""Nothing in the results moves: every recorded run's metrics equal the golden ones to 1e-9 relative
(or 1e-12 absolute in SI units, for metrics that are zero up to round-off) on the numerical platform
that recorded them, and within the measured cross-platform spread on any other (platform.py).

The golden files were written by `python -m tests.golden.record` before the speed work (issue 15);
a change that is meant to move results regenerates them and says so in its commit.
"""

from __future__ import annotations

import json
import math
from typing import Any

import pytest

from cdm_console.tables import run_job

from .platform import fingerprint
from .record import golden_path, recorded_platforms

SAME_PLATFORM = (1e-9, 1e-12)
"""(relative, absolute in SI units: rad, N, N·m, s) on the recording platform; the absolute floor
compares metrics that are zero up to round-off (a settled error of 1e-13 rad, a V increase of 1e-15)."""
OTHER_PLATFORM = {"lims_elbow": (1e-6, 1e-12), "zylon_6dof": (1e-6, 1e-12), "cdsm_3dof": (3e-2, 1e-3)}
"""Tolerances on another platform, from runs under each OpenBLAS kernel (SkylakeX, Haswell/Zen,
Prescott) against one recording: LIMS moved by 0, the Zylon run's V-increase maximum by 4e-10
relative, the CDSM charging runs by up to 0.9 % (Theorem 2's path error, PID's final joint error)
and 1.4e-4 rad absolute on a rise that is zero up to round-off: its 0.1 N load cells turn last-bit
differences of the plant's tensions into one-quantum readings, which the closed loop carries on."""


def _close(a: Any, b: Any, tol: tuple[float, float]) -> bool:
    """Equal, with floats to tol's relative or absolute part (NaN equals NaN)."""
    if isinstance(a, float) or isinstance(b, float):
        if math.isnan(a) and math.isnan(b):
            return True
        return math.isclose(a, b, rel_tol=tol[0], abs_tol=tol[1])
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_close(x, y, tol) for x, y in zip(a, b, strict=True))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_close(a[k], b[k], tol) for k in a)
    return a == b


def _tolerance(robot: str) -> tuple[float, float]:
    """Same-platform tolerances where this platform recorded the robot's golden file, else the spread."""
    return SAME_PLATFORM if recorded_platforms().get(robot) == fingerprint() else OTHER_PLATFORM[robot]


def _cases() -> list[Any]:
    cases = []
    for robot in ("lims_elbow", "zylon_6dof", "cdsm_3dof"):
        for row in json.loads(golden_path(robot).read_text()):
            tag = "-".join([robot, row["experiment"], row["controller"], row["calibration"],
                            *(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                              for k, v in row["variant"].items())])
            cases.append(pytest.param(robot, row, id=tag))
    return cases


@pytest.mark.slow
@pytest.mark.parametrize(("robot", "golden"), _cases())
def test_metrics_match_golden(robot: str, golden: dict[str, Any]) -> None:
    result = run_job(robot, golden["experiment"], golden["controller"], golden["variant"], golden["calibration"])
    assert result["health"] == golden["health"]
    tol = _tolerance(robot)
    moved = {k: (v, result["metrics"].get(k)) for k, v in golden["metrics"].items()
             if not _close(v, result["metrics"].get(k), tol)}
    assert not moved, f"metrics moved (golden, now): {moved}"
    assert result["metrics"].keys() == golden["metrics"].keys()
