"""The plant as physics: energy conservation, convergence under a halved step, static equilibrium."""

from __future__ import annotations

import math

import pytest

from cdm_console.model.lims.cables import FkinModel, HookeCables
from cdm_console.model.lims.drive import HOLD
from cdm_console.model.lims.dynamics import ElbowDynamics
from cdm_console.sim.lims.plant import LimsPlant, PlantConfig, PlantState

from .conftest import run


def _free_plant(description, theta0: float, substeps: int = 1) -> LimsPlant:
    """No damping, no friction, no control, the motor held at the angle that balances theta = 0."""
    d = description
    fkin = FkinModel(d.n_segments, d.d_m, d.rho_m, scale=0.002, offset_m=5e-5, ripple_m=2e-5)
    config = PlantConfig(fkin, HookeCables(d.stiffness_n_per_m, d.pretension_n), d.rho_m, d.drum_inertia_kgm2,
                         damping_nms=0.0, plant_steps_per_drive=substeps, motor_held=True)
    dynamics = ElbowDynamics(d, 0.0)
    g0 = dynamics.gravity(0.0)
    q_eq = fkin.fkin(0.0) + g0 / (d.rho_m * fkin.dfkin(0.0)) / (2 * d.stiffness_n_per_m) / d.rho_m
    return LimsPlant(config, dynamics, PlantState(theta0, 0.0, q_eq, 0.0))


def test_energy_is_conserved_without_damping_or_input(description) -> None:
    """Over 10 s of free oscillation (motor held) the energy drifts < 1e-6 of the oscillation's energy.

    The amplitude (2 mrad) keeps both cables taut: a slack kink would (rightly) cost RK4 its order.
    """
    plant = _free_plant(description, theta0=0.002)
    equilibrium = _free_plant(description, theta0=0.0)
    e_eq = equilibrium.mechanical_energy()
    e0 = plant.mechanical_energy()
    worst = 0.0
    for _ in range(10_000):
        plant.advance(HOLD, 1e-3)
        worst = max(worst, abs(plant.mechanical_energy() - e0))
    assert e0 - e_eq > 1e-3  # a real oscillation (J)
    assert min(plant.tensions()) > 5.0
    assert worst / (e0 - e_eq) < 1e-6


def test_energy_error_is_fourth_order(description) -> None:
    """Halving the plant step cuts the energy error by about 2^4 (classic RK4)."""
    errors = []
    for substeps in (1, 2):
        plant = _free_plant(description, theta0=0.003, substeps=substeps)
        e0 = plant.mechanical_energy()
        for _ in range(1000):
            plant.advance(HOLD, 1e-3)
        errors.append(abs(plant.mechanical_energy() - e0))
    assert 8.0 < errors[0] / errors[1] < 40.0


def test_halving_the_plant_step_changes_exp1_mae_by_under_2_percent() -> None:
    coarse = run("exp1", "proposed", plant_substeps=1)["mae_deg"]
    fine = run("exp1", "proposed", plant_substeps=2)["mae_deg"]
    assert abs(coarse - fine) / fine < 0.02


def test_static_state_stays_put(description) -> None:
    plant = _free_plant(description, theta0=0.0)
    for _ in range(500):
        plant.advance(HOLD, 1e-3)
    assert abs(plant.state.theta) < 1e-12
    assert math.isclose(plant.cable_torque(), plant.dynamics.gravity(0.0), rel_tol=1e-9)


def test_raw_motor_reading_carries_the_unknown_offset() -> None:
    """The drive reports q in its homed coordinate; the raw q_m carries an offset only the plant knows."""
    import dataclasses

    from cdm_console.kits.lims_elbow import KIT

    sim = KIT.build("exp1", "proposed")
    sim.step()
    rows, offset = sim.record(), sim.description.truth["motor_offset"]
    assert rows["measurement.q"][0] == pytest.approx(rows["truth.q"][0])
    assert rows["measurement.q_m"][0] == pytest.approx(rows["truth.q"][0] + offset)
    knowledge = {f.name: getattr(sim.knowledge, f.name) for f in dataclasses.fields(sim.knowledge)}
    assert offset not in knowledge.values()  # no controller is handed the offset


def test_a_diverging_run_stops_itself_and_keeps_its_record() -> None:
    """K2 = 10 N·m·s/rad makes the 10 kHz drive loop unstable (K2 dt / J_rho = 6.7 > 2)."""
    from cdm_console.kits.lims_elbow import KIT

    sim = KIT.build("exp1", "proposed", overrides={"K2": 10.0})
    for _ in range(2000):
        sim.step()
    assert not sim.health.ok
    assert sim.health.reason.startswith("diverged at t = ")
    kept = sim.recorder.length
    assert 0 < kept < 2000
    sim.step()  # a stopped run stays stopped
    assert sim.recorder.length == kept


def test_the_cable_loop_diverges_at_1_khz(tmp_path) -> None:
    """The paper's remark: run at the joint-loop rate, the motor position loop is unstable."""
    import shutil

    from cdm_console.kits.lims_elbow import LimsKit

    from .conftest import ROBOT_FILE

    folder = tmp_path / "lims_elbow"
    shutil.copytree(ROBOT_FILE.parent, folder)
    path = folder / "robot.yaml"
    path.write_text(path.read_text(encoding="utf-8").replace("drive: {value: 10000", "drive: {value: 1000"),
                    encoding="utf-8")
    sim = LimsKit(path).build("exp1", "proposed")
    for _ in range(3000):
        sim.step()
    assert not sim.health.ok
