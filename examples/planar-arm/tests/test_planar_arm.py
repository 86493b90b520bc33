"""The planar arm as physics: the cable law in closed form, energy conserved, the hold still, the reach tracked."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest
from cdm_planar_arm.cables import pair_energy, pair_tensions
from cdm_planar_arm.description import ROBOT_FILE, load_description
from cdm_planar_arm.dynamics import ArmDynamics, build_model
from cdm_planar_arm.plant import ArmPlant, PlantState

from cdm_console.api import RobotFileError, check_plugins, get_kit, robot_names

D = load_description()


def test_the_pair_is_a_spring_of_2k_while_taut_and_one_cable_while_slack() -> None:
    k, f0 = 2.0e4, 60.0
    stretch = np.array([1.0e-3, -2.0e-3, 4.0e-3])  # taut, taut, beyond F0 / k: the '-' cable slack
    plus, minus = pair_tensions(k, f0, stretch)
    np.testing.assert_allclose(plus - minus, [2 * k * 1e-3, -2 * k * 2e-3, f0 + k * 4e-3])
    assert minus[2] == 0.0
    # the tension is the energy's slope: dV/ds = T+ - T- (central difference, 1e-9 m)
    h = 1e-9
    for s in stretch:
        slope = (pair_energy(k, f0, np.array([s + h])) - pair_energy(k, f0, np.array([s - h]))) / (2 * h)
        t_plus, t_minus = pair_tensions(k, f0, np.array([s]))
        assert slope == pytest.approx(float(t_plus[0] - t_minus[0]), rel=1e-5)


def _free_energy_drift(substeps: int) -> float:
    """Unpowered, undamped arm falling on its cables for 0.5 s (from pretension): the largest |E(t) - E(0)| (J)."""
    d = replace(D, motor_viscous_nms=0.0)
    dyn = ArmDynamics(build_model(d), d.tip_frame)
    theta = np.array([0.3, -0.4])
    q = d.pulley_radius_m / d.drum_radius_m * theta  # both cables of each pair at F0
    plant = ArmPlant(d, dyn, 1.8e4, 0.0, PlantState(theta, np.zeros(2), q, np.zeros(2)))
    e0, drift = plant.energy(), 0.0
    for _ in range(500):
        plant.advance(None, np.zeros(3), 1e-3, substeps)
        drift = max(drift, abs(plant.energy() - e0))
    return drift


def test_energy_is_conserved_and_its_error_shrinks_with_the_time_step() -> None:
    coarse, fine = _free_energy_drift(4), _free_energy_drift(8)
    assert coarse < 5e-3  # J (2.3e-3 measured), while about 3 J pass from gravity to the links, motors and cables
    assert fine == pytest.approx(0.5 * coarse, rel=0.1)  # first order: halving the step halves the error


def test_pinocchio_gravity_matches_the_closed_form_of_two_uniform_links() -> None:
    dyn = ArmDynamics(build_model(D), D.tip_frame)
    g = dyn.gravity(np.zeros(2))  # both links horizontal: m g (lever) at each joint, negative (theta > 0 lowers)
    assert g[1] == pytest.approx(-0.3 * 9.81 * 0.125)
    assert g[0] == pytest.approx(-(0.5 * 9.81 * 0.15 + 0.3 * 9.81 * (0.3 + 0.125)))
    nominal = ArmDynamics(build_model(D, masses_kg=D.nominal_masses_kg), D.tip_frame).gravity(np.zeros(2))
    assert nominal[1] == pytest.approx(g[1] * D.nominal_masses_kg[1] / 0.3)  # knowledge differs from truth


def test_the_run_starts_at_rest_and_the_reach_is_tracked_without_slack() -> None:
    kit = get_kit("planar_arm")
    sim = kit.build("reach", "pd_gravity", overrides={"target1_deg": 0.0, "target2_deg": 0.0})
    for _ in range(100):
        sim.step()
    assert np.abs(sim.plant.state.theta).max() < np.radians(0.5)  # nominal-model mismatch only: a small sag
    result = json.loads(subprocess.run([sys.executable, "-m", "cdm_console.cli", "run", "--robot", "planar_arm",
                                        "--json"], capture_output=True, text=True, check=True, timeout=120).stdout)
    metrics = result["metrics"]
    assert metrics["final_err_deg"] < 0.2 and metrics["max_abs_err_deg"] < 2.0  # 0.05 and 1.25 measured
    assert metrics["min_tension_n"] > D.slack_warning_n


def test_it_is_a_robot_beside_the_shipped_ones(tmp_path) -> None:
    """Listed, recorded as a session, and its claims checked, like a shipped robot."""
    assert "planar_arm" in robot_names() and not [p for p in check_plugins() if "planar_arm" in p]
    env = {**os.environ, "CDM_CONSOLE_SESSIONS": str(tmp_path)}

    def cli(*args: str) -> str:
        return subprocess.run([sys.executable, "-m", "cdm_console.cli", *args], capture_output=True, text=True,
                              check=True, timeout=120, env=env).stdout

    cli("run", "--robot", "planar_arm", "--set", "move_time_s=0.5", "--save", "reach")
    shown = cli("sessions", "show", "reach")
    assert "planar_arm" in shown and "pd_gravity" in shown and "move_time_s" in shown
    claims = json.loads(cli("claims", "--robot", "planar_arm", "--json", "--workers", "1"))
    assert {c["id"] for c in claims} == {"reach.no_slack", "reach.settles"} and all(c["holds"] for c in claims)


def test_a_bad_robot_file_is_one_line_naming_the_field(tmp_path) -> None:
    bad = tmp_path / "robot.yaml"
    bad.write_text(ROBOT_FILE.read_text().replace("pretension_n: 60.0", "pretension_n: -60.0"))
    (tmp_path / "planar_arm.urdf").write_text(D.urdf_path.read_text())
    with pytest.raises(RobotFileError, match=r"robot.yaml: cables.pretension_n: expected a non-negative number"):
        load_description(bad)
