"""robot.yaml: Table 1 and Table 2 values in SI, refusals, and the shipped URDF kept in step."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cdm_console.model.robot_file import RobotFileError
from cdm_console.model.zylon.description import ROBOT_DIR, ZylonDescription, load_description
from cdm_console.model.zylon.urdf import build_urdf


def test_tables_read_in_si(desc: ZylonDescription) -> None:
    arm = desc.arm
    assert arm.n == 6
    np.testing.assert_allclose(arm.mass_kg, [2.16, 2.16, 1.55, 1.55, 1.3, 1.3])
    np.testing.assert_allclose(arm.com_m, [0.197, 0.197, 0.170, 0.170, 0.136, 0.136])
    np.testing.assert_allclose(arm.link_length_m, 0.5)
    np.testing.assert_allclose(arm.pulley_radius_m, 0.055)
    np.testing.assert_allclose(arm.cable_length_m, [1.0, 1.5, 2.0, 2.5, 2.9, 3.4])
    assert arm.joint_limit_rad == pytest.approx(np.pi / 3, rel=1e-15)
    assert (desc.cable.k1_n, desc.cable.c2_ns, desc.cable.k3_n, desc.cable.c3_ns) == (2.933e5, 5.78e9, 7.67e6, 9.08e7)
    unc = desc.cable_uncertainty
    assert (unc.k1_n, unc.c2_ns, unc.k3_n, unc.c3_ns) == (1.73e4, 1.33e9, 1.74e6, 2.23e7)
    # d1 = (c2 + c3)/(c2 c3), d2 = 1/c3 (Section 2.3.1).
    assert desc.cable.d1 == pytest.approx(1 / 5.78e9 + 1 / 9.08e7, rel=1e-14)
    assert desc.cable.d2 == pytest.approx(1 / 9.08e7, rel=1e-14)


def test_inertia_assumption_is_a_solid_cylinder(desc: ZylonDescription) -> None:
    arm = desc.arm
    expected = arm.mass_kg * (3 * 0.055**2 + 0.5**2) / 12
    np.testing.assert_allclose(arm.inertia_yy_kgm2, expected, rtol=1e-14)


def _write_variant(tmp_path: Path, old: str, new: str) -> Path:
    text = (ROBOT_DIR / "robot.yaml").read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "robot.yaml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("unit: kg, source", "unit: lb, source", "arm.module_mass.unit: expected kg"),
        ("[197, 197, 170, 170, 136, 136]", "[197, 197, 170, 170, 136]", "arm.module_com.value: expected 6"),
        ("[197, 197, 170, 170, 136, 136]", "[197, 197, -170, 170, 136, 136]", "arm.module_com.value[2]: must be > 0"),
        ('source: "Table 1, K_1"', 'note: "no source"', "cable.k1.source: every number needs a source"),
        ("uncertainty: 1.73e+4, ", "", "cable.k1.uncertainty: missing; expected a number"),
    ],
)
def test_bad_files_are_refused_naming_the_field(tmp_path: Path, old: str, new: str, message: str) -> None:
    with pytest.raises(RobotFileError, match=message.replace("{", r"\{").replace("[", r"\[")):
        load_description(_write_variant(tmp_path, old, new))


def test_shipped_urdf_is_the_generated_one(desc: ZylonDescription) -> None:
    assert (ROBOT_DIR / "zylon_6dof.urdf").read_text(encoding="utf-8") == build_urdf(desc.arm)


def test_description_round_trips_default_file() -> None:
    assert load_description(ROBOT_DIR / "robot.yaml").arm.n == 6
