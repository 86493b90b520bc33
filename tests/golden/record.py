"""Record every robot's table runs (experiment x controller x variant) and their metrics as golden JSON.

`python -m tests.golden.record [ROBOT ...]` rewrites `tests/golden/<robot>.json` from the code as it
is; `test_golden.py` reruns the same jobs and asks for the same metrics to 1e-9 relative. Regenerate
only when a change is meant to move results, and say so in the commit.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

from cdm_console.registry import get_kit, robot_names
from cdm_console.tables import run_job, table_jobs

from .platform import fingerprint

HERE = Path(__file__).resolve().parent
PLATFORMS = HERE / "platform.json"
"""Which numerical platform (platform.fingerprint) recorded each robot's golden file."""


def golden_path(robot: str) -> Path:
    """Where robot's golden metrics live."""
    return HERE / f"{robot}.json"


def jobs(robot: str) -> list[tuple[str, str, dict[str, Any], str]]:
    """The table jobs, plus every controller on each experiment's first variant and, where the robot
    has calibrations, the first table job with the plant's own kinematics ('oracle')."""
    kit = get_kit(robot)
    found = [(e, c, v, "none") for e, c, v in table_jobs(kit)]
    for experiment in kit.experiments:
        first = kit.variants(experiment)[0]
        found += [(experiment, c, first, "none") for c in kit.controllers
                  if (experiment, c, first, "none") not in found]
    if "oracle" in getattr(sys.modules[type(kit).__module__], "CALIBRATION_MODES", ()):
        found.append((*found[0][:3], "oracle"))
    return found


def record(robot: str) -> list[dict[str, Any]]:
    """Every job of `robot` with its metrics and health."""
    return [{"experiment": e, "controller": c, "variant": v, "calibration": cal, **run_job(robot, e, c, v, cal)}
            for e, c, v, cal in jobs(robot)]


def recorded_platforms() -> dict[str, str]:
    """robot -> fingerprint of the platform that recorded its golden file."""
    return json.loads(PLATFORMS.read_text()) if PLATFORMS.exists() else {}


def main(robots: list[str]) -> None:
    """Write the golden file of each robot and note the platform that wrote it."""
    platforms = recorded_platforms()
    for robot in robots or robot_names():
        golden_path(robot).write_text(json.dumps(record(robot), indent=1, sort_keys=True) + "\n")
        platforms[robot] = fingerprint()
        print(f"wrote {golden_path(robot)}")
    PLATFORMS.write_text(json.dumps(platforms, indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
