"""Every plant-truth number of every shipped robot comes from its robot file: change it in a copy
of the file, build a run from the copy, and the plant uses the new value."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from cdm_console.model.cdsm.description import perturbed
from cdm_console.registry import ROBOTS_DIR, get_kit


def _lims_motor_offset(sim: Any) -> float:
    sim.step()
    record = sim.record()
    return float(record["measurement.q_m"][0] - record["measurement.q"][0])


def _cdsm_routing(std_m: float | None = None, seed: int | None = None) -> Callable[[Any], bool]:
    def probe(sim: Any) -> bool:
        d = sim.desc
        expected = perturbed(sim.nominal_routing, d.routing_error_m if std_m is None else std_m,
                             d.routing_error_seed if seed is None else seed)
        return bool(np.allclose(sim.plant.routing.local_m, expected.local_m, rtol=0, atol=1e-15))
    return probe


# (robot, section, field, new value in the file's unit, probe of the built run, what the probe must return)
CASES = [
    ("lims_elbow", "plant_truth", "damping", 0.9, lambda s: s.plant.config.damping_nms, 0.9),
    ("lims_elbow", "plant_truth", "true_fkin_scale", 0.04, lambda s: s.plant.config.fkin.scale, 0.04),
    ("lims_elbow", "plant_truth", "true_fkin_offset", 0.3, lambda s: s.plant.config.fkin.offset_m, 3e-4),
    ("lims_elbow", "plant_truth", "true_fkin_ripple", 0.1, lambda s: s.plant.config.fkin.ripple_m, 1e-4),
    ("lims_elbow", "plant_truth", "motor_offset", 1.2, _lims_motor_offset, 1.2),
    ("lims_elbow", "cables", "stiffness", 90, lambda s: s.plant.config.cables.stiffness_n_per_m, 9e4),
    ("lims_elbow", "cables", "pretension", 40, lambda s: s.plant.config.cables.pretension_n, 40.0),
    ("cdsm_3dof", "plant_truth", "routing_error", 3.0, _cdsm_routing(std_m=3e-3), True),
    ("cdsm_3dof", "plant_truth", "routing_error_seed", 7, _cdsm_routing(seed=7), True),
    ("cdsm_3dof", "joints", "viscous_friction", 1.5, lambda s: s.plant.friction, 1.5),
    ("cdsm_3dof", "cables", "stiffness", 200, lambda s: s.plant.k, 2e5),
    ("cdsm_3dof", "cables", "damping", 3000, lambda s: s.plant.c, 3000.0),
    ("zylon_6dof", "cable", "k1", 3.1e5, lambda s: s.true_cables[0].k1_n, 3.1e5),
    ("zylon_6dof", "cable", "c2", 6.0e9, lambda s: s.true_cables[0].c2_ns, 6.0e9),
    ("zylon_6dof", "cable", "k3", 8.0e6, lambda s: s.true_cables[0].k3_n, 8.0e6),
    ("zylon_6dof", "cable", "c3", 9.5e7, lambda s: s.true_cables[0].c3_ns, 9.5e7),
]


def _copy_with(tmp_path: Path, robot: str, section: str, field: str, value: Any) -> Path:
    folder = tmp_path / robot
    shutil.copytree(ROBOTS_DIR / robot, folder)
    path = folder / "robot.yaml"
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    data[section][field]["value"] = value
    path.write_text(yaml.safe_dump(data, allow_unicode=True, sort_keys=False), encoding="utf-8")
    return path


@pytest.mark.parametrize(("robot", "section", "field", "value", "probe", "expected"), CASES,
                         ids=[f"{c[0]}:{c[1]}.{c[2]}" for c in CASES])
def test_the_plant_uses_the_robot_files_value(tmp_path: Path, robot: str, section: str, field: str, value: Any,
                                              probe: Callable[[Any], Any], expected: Any) -> None:
    kit = get_kit(robot)
    shipped = probe(kit.build(kit.default_experiment, kit.default_controller))
    assert shipped != pytest.approx(expected), "choose a value that differs from the shipped one"
    copy = kit.with_robot_file(_copy_with(tmp_path, robot, section, field, value))
    assert probe(copy.build(copy.default_experiment, copy.default_controller)) == pytest.approx(expected, rel=1e-12)


def test_every_plant_truth_field_is_covered() -> None:
    """A plant_truth field added to a robot file must be added to CASES too."""
    for robot in ("lims_elbow", "cdsm_3dof"):
        data = yaml.safe_load((ROBOTS_DIR / robot / "robot.yaml").read_text(encoding="utf-8"))
        covered = {c[2] for c in CASES if c[0] == robot and c[1] == "plant_truth"}
        assert set(data["plant_truth"]) == covered, robot
