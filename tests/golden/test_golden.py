"""Nothing in the results moves: every recorded run's metrics equal the golden ones to 1e-9 relative
(or 1e-12 absolute in SI units, for metrics that are zero up to round-off).

The golden files were written by `python -m tests.golden.record` before the speed work (issue 15);
a change that is meant to move results regenerates them and says so in its commit.
"""

from __future__ import annotations

import json
import math
from typing import Any

import pytest

from cdm_console.tables import run_job

from .record import golden_path

RTOL = 1e-9
ATOL = 1e-12
"""Round-off floor in SI units (rad, N, N·m, s): metrics that are zero up to round-off (a settled
error of 1e-13 rad, a V increase of 1e-15) are compared absolutely."""


def _close(a: Any, b: Any) -> bool:
    """Equal, with floats to RTOL relative or ATOL absolute (NaN equals NaN)."""
    if isinstance(a, float) or isinstance(b, float):
        if math.isnan(a) and math.isnan(b):
            return True
        return math.isclose(a, b, rel_tol=RTOL, abs_tol=ATOL)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_close(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_close(a[k], b[k]) for k in a)
    return a == b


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
    moved = {k: (v, result["metrics"].get(k)) for k, v in golden["metrics"].items()
             if not _close(v, result["metrics"].get(k))}
    assert not moved, f"metrics moved (golden, now): {moved}"
    assert result["metrics"].keys() == golden["metrics"].keys()
