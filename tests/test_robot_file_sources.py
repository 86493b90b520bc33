"""Every source in a shipped robot file cites the paper or says `assumption: ...`, never the project's
own bookkeeping; and an experiment's numbers live in the robot file, not in a declared default."""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

from cdm_console.control.trajectories import TRAJECTORY_PARAMS
from cdm_console.kits.lims_elbow import LimsKit
from cdm_console.registry import ROBOTS_DIR
from cdm_console.sim.lims.params import rig_params

CITES = re.compile(r"^(Sec\.|Section|Appendix|Table|Fig\.|Figs\.|eq\.|assumption: )")


def _sources(node: Any, where: str) -> Iterator[tuple[str, str]]:
    if isinstance(node, dict):
        for key, value in node.items():
            if key == "source":
                yield where, str(value)
            else:
                yield from _sources(value, f"{where}.{key}")
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield from _sources(value, f"{where}[{index}]")


@pytest.mark.parametrize("path", sorted(ROBOTS_DIR.glob("*/robot.yaml")), ids=lambda p: p.parent.name)
def test_every_source_cites_the_paper_or_says_assumption(path: Path) -> None:
    bad = [f"{where}: {text}" for where, text in _sources(yaml.safe_load(path.read_text(encoding="utf-8")), "")
           if not CITES.match(text)]
    assert bad == []


@pytest.mark.parametrize("path", sorted(ROBOTS_DIR.glob("*/*.yaml")), ids=lambda p: f"{p.parent.name}/{p.name}")
def test_no_source_points_at_the_projects_own_issues(path: Path) -> None:
    found = [where for where, text in _sources(yaml.safe_load(path.read_text(encoding="utf-8")), "")
             if re.search(r"\bissues?\b", text, re.IGNORECASE)]
    assert found == []


def test_lims_experiment_numbers_are_not_copied_into_declared_defaults() -> None:
    """A rig or trajectory parameter an experiment sets has a default unlike any experiment's number
    (zero, off, is allowed: no load, no offset); the numbers live in the robot file."""
    kit = LimsKit()
    values: dict[str, set[Any]] = {}
    for entry in kit.description.experiments.values():
        for layer in (entry.get("set") or {}, *(entry.get("variants") or [])):
            for name, value in layer.items():
                values.setdefault(name, set()).add(value)
    copies = [f"{p.name} = {p.default}" for p in (*rig_params(kit.description), *TRAJECTORY_PARAMS)
              if p.default in values.get(p.name, set()) and p.default not in (0, False) and not p.choices]
    assert copies == []
