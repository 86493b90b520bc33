"""High-level laws (15)-(22), the tension loop (58)-(59) and the gain conditions (23), (24), (64)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pinocchio as pin

from cdm_console.control.cdsm.conditions import condition_23, condition_24, condition_64
from cdm_console.control.cdsm.distribution import TensionDistributor, null_space
from cdm_console.control.cdsm.high_level import AdaptiveRobust, Reference
from cdm_console.control.cdsm.pid_tuning import effective_inertia, pole_placement_gains
from cdm_console.control.cdsm.tension_control import TensionController
from cdm_console.model.cdsm.dynamics import build_model
from cdm_console.sim.cdsm.plant import CdsmPlant
from cdm_console.sim.cdsm.simulation import CdsmSimulation

from .conftest import finished_run

THEOREM1 = {"Lambda": 5.0, "KD_1": 5.0, "KD_2": 10.0, "KD_3": 5.0, "rho": 130.0, "eps1": 0.8,
            **{f"Kpi_{i}": 1e5 for i in range(1, 14)}}
THEOREM2 = {"Lambda": 0.8, "KD_1": 5.0, "KD_2": 5.0, "KD_3": 5.0, "lambda_s": 0.5, "beta0": 0.01, "beta": 0.01,
            "eps2": 0.04, **{f"Kpi_{i}": 1e5 for i in range(1, 14)}}


def _law(desc, theorem: int, gains: dict, scale: float = 0.9) -> AdaptiveRobust:
    pi = desc.paper_pi(0.5)
    return AdaptiveRobust(theorem, desc.arm.lengths_m, dict(gains), scale * pi, 0.0 * pi - 2 * abs(pi),
                          2 * abs(pi) + pi, varsigma_hat=15.0)


def test_boundary_layer_makes_the_robust_term_continuous(desc) -> None:
    """omega of (52): rho sigma/|sigma| outside the layer, rho sigma/eps1 inside; equal on its edge."""
    law = _law(desc, 1, {**THEOREM1, **{f"KD_{j}": 0.0 for j in (1, 2, 3)}}, scale=0.0)
    q = np.array([-2.4, 1.7, 0.8])
    direction = np.array([0.6, 0.0, 0.8])
    for size, expected in ((3.0, 130.0), (0.8, 130.0), (0.4, 130.0 * 0.4 / 0.8)):
        law.pi_hat = 0.0 * law.pi_hat
        ref = Reference(q, size * direction, np.zeros(3))  # sigma = qd_d - qd with q_tilde = 0
        mu = law.step(q, np.zeros(3), ref, 0.0)  # pi_hat = 0 and K_D = 0: mu is omega alone
        assert np.allclose(mu, expected * direction, atol=1e-9)


def test_theorem2_projection_and_leakage(desc) -> None:
    law = _law(desc, 2, THEOREM2)
    q = np.array([-2.4, 1.7, 0.8])
    ref = Reference(q, np.zeros(3), np.zeros(3))
    start = law.pi_hat.copy()
    for _ in range(100):  # sigma = 0: only the leakage -beta0 K^-1 pi_hat and -beta vs act
        law.step(q, np.zeros(3), ref, 1.0)
    shrink = np.abs(law.pi_hat) < np.abs(start)
    assert shrink[start != 0].all()  # leakage pulls pi_hat towards zero (the sign the proof needs)
    assert law.varsigma_hat < 15.0
    far = Reference(q + 3.0, np.full(3, 50.0), np.zeros(3))
    for _ in range(200):
        law.step(q, np.zeros(3), far, 1.0)
        assert (law.pi_hat >= law.pi_low - 1e-12).all() and (law.pi_hat <= law.pi_high + 1e-12).all()
        assert 0.0 <= law.varsigma_hat <= law.varsigma_max


def _closed_loop(desc, theorem: int, gains: dict, scale: float) -> tuple[float, float]:
    """(|q_tilde|, |sigma|) after 2 s of the law driving the rigid arm directly.

    Ideal torques at 0.2 ms, close to continuous time: the boundary-layer gain rho/eps1 of Table 3 is
    too high for a 1 ms loop on the bare link inertias (it chatters), the point the robot.yaml note makes.
    """
    model = build_model(desc)
    data = model.createData()
    law = _law(desc, theorem, gains, scale)
    q_d = np.array([-2.4, 1.7, 0.8])
    q, qd = q_d + 0.15, np.zeros(3)
    ref = Reference(q_d, np.zeros(3), np.zeros(3))
    dt = 2e-4
    for _ in range(round(2.0 / dt)):
        tau = law.step(q, qd, ref, dt)
        qd = qd + dt * pin.aba(model, data, q, qd, tau - 0.5 * qd)
        q = q + dt * qd
    return float(np.linalg.norm(q_d - q)), float(np.linalg.norm(law.sigma))


def test_both_theorems_stabilise_the_rigid_arm_with_ideal_torques(desc) -> None:
    """From 0.26 rad off: Theorem 1 ends inside its boundary layer (UUB, Remark 2) and converges
    with an exact model; Theorem 2 reaches sigma = 0 fast and then slides with q_tilde ~ exp(-Lambda t)."""
    error, sigma = _closed_loop(desc, 1, THEOREM1, 0.9)
    assert sigma < THEOREM1["eps1"] and error < 0.02
    exact, _ = _closed_loop(desc, 1, THEOREM1, 1.0)
    assert exact < 1e-3
    error2, _ = _closed_loop(desc, 2, THEOREM2, 0.9)
    on_surface = np.sqrt(3) * 0.15 * np.exp(-THEOREM2["Lambda"] * 2.0)
    assert abs(error2 / on_surface - 1.0) < 0.1


def test_pid_preset_is_the_pole_placement_rule(desc, reference) -> None:
    """Three poles at -Lambda of Table 3 on each joint's effective inertia at q_d(0): the preset is
    the rule's output, not a fit to the charging metric."""
    q0 = reference.at(0.0)[0]
    inertia = effective_inertia(desc, q0)
    assert np.allclose(inertia, [7.664, 3.178, 0.330], atol=1e-3)  # link M_ii + ball screws via the cables
    rule = pole_placement_gains(desc, q0, desc.presets["theorem1"]["values"]["Lambda"])
    preset = desc.presets["pid"]["values"]
    assert all(np.isclose(preset[name], value, atol=0.006) for name, value in rule.items())
    w = 5.0
    for j, inertia_j in enumerate(inertia, start=1):  # J s^3 + (Kd + F) s^2 + Kp s + Ki = J (s + w)^3
        poly = [inertia_j, rule[f"Kd_{j}"] + desc.joint_friction, rule[f"Kp_{j}"], rule[f"Ki_{j}"]]
        assert np.allclose(np.roots(poly), -w, atol=1e-3 * w)


def test_pid_starts_from_an_empty_integral_and_learns_gravity(reference) -> None:
    """Started at t = 0 like the theorems, the model-free PID has no g: from rest at q_d(0) (no
    offset) the arm first falls (gravity does positive work, g . dq < 0) by ~55 mm within 0.5 s,
    then the integral takes over the holding torque, Ki int(q_tilde) -> g(q) (within 1.5 N·m at 8 s)."""
    sim = finished_run("pid", initial_error=0.0)
    rec = sim.record()
    t, path_mm = rec["t"], 1e3 * rec["truth.path_error_m"]
    q = np.column_stack([rec[f"truth.q{j}"] for j in (1, 2, 3)])
    q0 = reference.at(0.0)[0]
    assert float(sim.plant.gravity(q0) @ (q[np.searchsorted(t, 0.05)] - q0)) < 0.0
    assert path_mm[t <= 0.5].max() > 40.0
    assert path_mm[t > 3.0].mean() < 2.0
    ki = np.array([sim.params[f"Ki_{j}"] for j in (1, 2, 3)])
    assert np.allclose(ki * sim.high.integral, sim.plant.gravity(sim.plant.state.q), atol=1.5)


def test_a_pid_started_holding_the_arm_does_not_sag() -> None:
    """pid_start = holding preloads the integral with the nominal g(q(0)): the arm stays on the path."""
    rec = finished_run("pid", initial_error=0.0, pid_start="holding").record()
    assert 1e3 * rec["truth.path_error_m"][rec["t"] <= 0.5].max() < 2.0


def _internal_force_step(desc, cable_damping: float) -> tuple[list[float], float]:
    """Max tension error per tick over 6 s, and the arm's drift, when the desired tensions move
    along ker(J) (the arm should stay) under the tension loop of Theorem 3 alone."""
    sim = CdsmSimulation("theorem1")
    plant = CdsmPlant(replace(desc, cable_damping=cable_damping), sim.plant.routing, sim.plant.friction,
                      cable_stiffness=1e5, plant_step_s=1e-3)
    q0 = sim.plant.state.q.copy()
    jac = plant.routing.evaluate(q0, np.zeros(3), desc.arm.lengths_m).jacobian
    hold = TensionDistributor().solve(jac, plant.gravity(q0), 150.0, 1500.0).tensions
    plant.reset(q0, hold)
    low = TensionController(desc.actuator, {"Lambda1": 1.0, "K_s": 3.0, "K_r": 2.0})
    target = hold + null_space(jac) @ np.array([0.0, 30.0, -20.0])
    x_prev = plant.state.x.copy()
    errors = []
    for _ in range(1500):
        xd = (plant.state.x - x_prev) / 0.004
        x_prev = plant.state.x.copy()
        plant.advance(low.step(target, plant.tension, xd, np.zeros(6), 0.004), 0.004)
        errors.append(float(np.abs(target - plant.tension).max()))
    return errors, float(np.abs(plant.state.q - q0).max())


def test_tension_loop_tracks_an_internal_force_change_without_moving_the_arm(desc) -> None:
    errors, drift = _internal_force_step(desc, desc.cable_damping)
    assert errors[0] > 10.0
    assert max(errors[-250:]) < 0.5  # N, during the last second of 6 s
    assert drift < 2e-3


def test_tension_loop_needs_the_cable_damping(desc) -> None:
    """(58)-(59) integrate the tension error twice; the 41 kg reflected slider on the cable spring
    is then only stabilised by damping in the cable (robot.yaml: cables.damping)."""
    errors, _ = _internal_force_step(desc, 0.0)
    assert max(errors[-250:]) > 100.0


def test_gain_conditions_of_the_papers_tables(desc) -> None:
    # Table 4 (0.5 < alpha = 0.8 <= 1): (24) holds whatever F
    assert all(c.holds for c in condition_24(0.8, np.array([5.0, 5.0, 5.0]), 0.5))
    # Table 3's alpha = 5 needs K_D < F/4: with F = 0.5 N·m·s/rad it does not hold (not needed by Theorem 1)
    assert not any(c.holds for c in condition_24(5.0, np.array([5.0, 10.0, 5.0]), 0.5))
    assert condition_24(5.0, np.array([0.1, 0.1, 0.1]), 0.5)[0].holds
    assert condition_23(130.0, 120.0).holds and not condition_23(130.0, 131.0).holds
    kr, lam, lam2 = condition_64(1.0, 3.0, 2.0, 6, 0.5, 0.5)
    assert kr.holds and lam.holds
    # rho_bar = sqrt(2) sqrt(6) = sqrt(12): rho_bar^2 / (4 K_s) = 1 > lambda_min(Lambda2) = 1/2
    assert not lam2.holds and "= 1" in lam2.detail
    assert condition_64(1.0, 7.0, 2.0, 6, 0.5, 0.5)[2].holds
