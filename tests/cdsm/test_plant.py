"""The plant: static equilibrium, energy conservation and passivity, step-size convergence."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pinocchio as pin

from cdm_console.control.cdsm.distribution import TensionDistributor
from cdm_console.sim.cdsm.plant import CdsmPlant
from cdm_console.sim.cdsm.plant_kernel import input_tensions
from cdm_console.sim.cdsm.simulation import CdsmSimulation

from .conftest import finished_run

KICK = (0.3, -0.4, 0.8)
"""Joint velocities (rad/s) given to the arm at rest in the energy tests."""


def _plant(desc, *, mu=0.2, damping=True, friction=0.5, step=1e-3):
    # undamped: no cable or screw damping, and sliders so heavy that they stay where they are, so
    # the arm swings on its six elastic cables about a stable equilibrium
    d = desc if damping else replace(desc, cable_damping=0.0,
                                     actuator=replace(desc.actuator, slider_damping=0.0, slider_mass_kg=1e9))
    return CdsmPlant(d, replace(desc.routing, mu=mu), friction, cable_stiffness=1e5,
                     plant_step_s=step)


def _held(plant, q):
    """Input tensions that hold q against gravity (least norm, >= 100 N)."""
    jac = plant.routing.evaluate(q, np.zeros(3), plant.desc.arm.lengths_m).jacobian
    return TensionDistributor().solve(jac, plant.gravity(q), 100.0, 1500.0).tensions


def _energy(plant) -> float:
    """Kinetic energy of arm and sliders plus gravity and cable-spring energy (arm terms from Pinocchio)."""
    s, lengths = plant.state, plant.desc.arm.lengths_m
    mass = pin.crba(plant.model, plant.data, s.q)
    mass = np.triu(mass) + np.triu(mass, 1).T
    cables = plant.routing.evaluate(s.q, s.v, lengths)
    stretch = cables.cable_lengths_m + s.x - plant.free_length
    potential = pin.computePotentialEnergy(plant.model, plant.data, s.q)
    taut = np.maximum(stretch, 0.0)  # a slack cable stores nothing
    return 0.5 * s.v @ mass @ s.v + 0.5 * plant.mass * s.xd @ s.xd + 0.5 * plant.k * taut @ taut + potential


def test_arm_held_by_its_equilibrium_tensions_stays_put(desc) -> None:
    plant = _plant(desc)
    q0 = np.array([-2.45, 1.74, 0.80])
    tensions = _held(plant, q0)
    plant.reset(q0, tensions)
    for _ in range(250):
        plant.advance(desc.actuator.lead_m_per_rad * tensions, 0.004)
    assert np.abs(plant.state.q - q0).max() < 1e-9
    assert np.allclose(plant.tension, tensions, atol=1e-6)


def _free_motion_energy(desc, mu: float, step: float) -> np.ndarray:
    """Energy every 4 ms of 1 s of free motion from a kicked equilibrium (sliders held, forces constant)."""
    plant = _plant(desc, mu=mu, damping=False, friction=0.0, step=step)
    q0 = np.array([-2.45, 1.74, 0.80])
    tensions = _held(plant, q0)
    plant.reset(q0, tensions)
    plant.state.v[:] = KICK
    force_torque = desc.actuator.lead_m_per_rad * tensions
    energy = [_energy(plant) - (force_torque / desc.actuator.lead_m_per_rad) @ plant.state.x]
    for _ in range(250):
        plant.advance(force_torque, 0.004)
        # the held slider force does work F x: include it as potential of a constant force
        energy.append(_energy(plant) - (force_torque / desc.actuator.lead_m_per_rad) @ plant.state.x)
    return np.array(energy)


def test_frictionless_undamped_plant_conserves_energy_and_converges(desc) -> None:
    coarse = _free_motion_energy(desc, 0.0, 1e-3)
    fine = _free_motion_energy(desc, 0.0, 2.5e-4)
    drift_coarse = np.abs(coarse - coarse[0]).max()
    drift_fine = np.abs(fine - fine[0]).max()
    kick = _kick_energy(desc)
    assert drift_fine < 0.05 * kick
    assert drift_fine < drift_coarse / 3.0  # at least first order in the step (semi-implicit Euler)


def test_capstan_friction_makes_the_plant_lose_energy(desc) -> None:
    energy = _free_motion_energy(desc, 0.2, 2.5e-4)
    frictionless = _free_motion_energy(desc, 0.0, 2.5e-4)
    drift = np.abs(frictionless - frictionless[0]).max()
    loss = energy[0] - energy[-1]
    assert loss > 10 * drift  # friction took a clear share of the kick
    assert loss < _kick_energy(desc) + drift  # ... but not more than there was to take
    assert np.diff(energy).max() < drift  # and it never feeds energy in beyond the integration error


def _kick_energy(desc) -> float:
    plant = _plant(desc, damping=False, friction=0.0)
    q0 = np.array([-2.45, 1.74, 0.80])
    plant.reset(q0, _held(plant, q0))
    rest = _energy(plant)
    plant.state.v[:] = KICK
    return _energy(plant) - rest


def test_halving_the_plant_step_changes_the_charging_run_little() -> None:
    coarse = finished_run("pid").metrics()
    fine = finished_run("pid", plant_step=0.5).metrics()
    assert abs(fine["ee_path_err_mean_mm"] - coarse["ee_path_err_mean_mm"]) < 0.03 * coarse["ee_path_err_mean_mm"]
    assert abs(fine["joint_err_norm_mean"] - coarse["joint_err_norm_mean"]) < 0.03 * coarse["joint_err_norm_mean"]
    t1 = finished_run("theorem1").metrics()
    t1_fine = finished_run("theorem1", plant_step=0.5).metrics()
    assert abs(t1_fine["ee_path_err_mean_mm"] - t1["ee_path_err_mean_mm"]) < 0.03 * t1["ee_path_err_mean_mm"]


def test_cables_are_unilateral_and_slack_is_flagged(desc) -> None:
    stretch = np.array([-1e-3, 0.0, 2e-3, 2e-3])
    rate = np.array([0.0, 0.1, 0.01, -1.0])  # the last one would have to push: it goes slack instead
    assert np.allclose(input_tensions(stretch, rate, 1e5, 2000.0), [0.0, 0.0, 220.0, 0.0])
    sim = CdsmSimulation("pid")
    plant = sim.plant
    plant.reset(plant.state.q, np.array([300.0, 300.0, 300.0, 0.0, 300.0, 300.0]))
    assert sim.snapshot().alarms == ("cable4 slack",)


def test_load_cells_report_in_steps_of_their_resolution() -> None:
    rec = finished_run("theorem1").record()
    readings = np.concatenate([rec[f"measurement.tension{i}"] for i in range(1, 7)])
    assert np.allclose(readings / 0.1, np.round(readings / 0.1), atol=1e-6)
    truth = np.concatenate([rec[f"truth.tension{i}"] for i in range(1, 7)])
    assert np.abs(readings - truth).max() > 0.0  # they are not the truth


def test_slider_obeys_the_ball_screw_equations_8_and_9(desc) -> None:
    """tau_m = D tau0 + (J_m + J_s) theta_ddot + D (M_T x_ddot + C_T x_dot), with x = D theta."""
    plant = _plant(desc)
    q0 = np.array([-2.45, 1.74, 0.80])
    tensions = _held(plant, q0)
    plant.reset(q0, tensions)
    plant.state.xd[:] = np.linspace(-0.02, 0.03, 6)  # sliders already moving
    act, dt = desc.actuator, plant.dt
    motor_torque = act.lead_m_per_rad * tensions + np.array([0.02, -0.01, 0.0, 0.03, 0.01, -0.02])
    xd0 = plant.state.xd.copy()
    # input tension at the start of the step: k delta + c delta_dot, the arm at rest so delta_dot = x_dot
    tension0 = tensions + desc.cable_damping * xd0
    plant.advance(motor_torque, dt)  # one integration step
    x_ddot = (plant.state.xd - xd0) / dt
    theta_ddot = x_ddot / act.lead_m_per_rad
    rebuilt = (act.lead_m_per_rad * tension0 + (act.motor_inertia + act.screw_inertia) * theta_ddot
               + act.lead_m_per_rad * (act.slider_mass_kg * x_ddot + act.slider_damping * xd0))
    assert np.allclose(rebuilt, motor_torque, rtol=1e-9, atol=1e-12)
