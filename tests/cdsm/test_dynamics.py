"""Rigid-body dynamics: the paper's regressor against Pinocchio, Property 3, forward dynamics, Table 2."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from cdm_console.model.cdsm.dynamics import build_model
from cdm_console.model.cdsm.regressor import GRAVITY_M_S2, regressor
from cdm_console.model.planar_rigid_body import IdentificationError, forward_dynamics, identify, mass_matrix


@pytest.fixture(scope="module")
def model(desc):
    return build_model(desc)


def test_regressor_times_pi_equals_pinocchio_rnea(desc, model) -> None:
    data, pi, lengths = model.createData(), desc.paper_pi(0.7), np.array(desc.arm.lengths_m)
    rng = np.random.default_rng(5)
    for _ in range(50):
        q, qd, qdd = rng.normal(size=(3, 3)) * (np.pi, 2.0, 5.0)
        tau = pin.rnea(model, data, q, qd, qdd) + 0.7 * qd
        assert np.allclose(regressor(lengths, q, qd, qd, qdd) @ pi, tau, atol=1e-10)


def test_slotine_li_c_makes_mdot_minus_2c_skew(desc, model) -> None:
    """x^T (M_dot - 2C) x = 0 with C(q, qd) w = Phi(q, qd, w, 0) pi - g - F w (Property 3)."""
    data, pi, lengths, h = model.createData(), desc.paper_pi(0.0), np.array(desc.arm.lengths_m), 1e-6
    rng = np.random.default_rng(6)
    zero = np.zeros(3)
    for _ in range(20):
        q, qd, x = rng.normal(size=(3, 3))
        gravity = regressor(lengths, q, zero, zero, zero) @ pi
        c = np.column_stack([regressor(lengths, q, qd, e, zero) @ pi - gravity for e in np.eye(3)])
        m_dot = (pin.crba(model, data, q + h * qd) - pin.crba(model, data, q - h * qd)) / (2 * h)
        m_dot = np.triu(m_dot) + np.triu(m_dot, 1).T
        assert abs(x @ (m_dot - 2 * c) @ x) < 1e-7
        assert np.allclose(c @ qd + gravity, pin.rnea(model, data, q, qd, zero), atol=1e-10)


def test_pi_holds_table_2_in_the_papers_order(desc) -> None:
    pi = desc.paper_pi(0.5)
    masses, com_x, com_z, inertia = (5.0581, 4.7451, 3.4377), (0.069546, -0.073136, 0.055926), \
        (-0.15156, -0.15226, -0.037974), (0.067485, 0.074783, 0.025347)
    for k in range(3):
        assert pi[4 * k] == pytest.approx(masses[k])
        assert pi[4 * k + 1] == pytest.approx(masses[k] * com_z[k])  # pi_2 = m_1 r_z
        assert pi[4 * k + 2] == pytest.approx(masses[k] * com_x[k])  # pi_3 = m_1 r_x
        assert pi[4 * k + 3] == pytest.approx(inertia[k] + masses[k] * (com_z[k] ** 2 + com_x[k] ** 2))
    assert pi[12] == 0.5


def test_rigid_body_terms_identified_from_pinocchio_reproduce_crba_and_aba(desc, model) -> None:
    """The compiled plant's M(q) and forward dynamics, fitted to rnea at build time, on fresh states."""
    lengths = np.array(desc.arm.lengths_m)
    pi_rb = identify(model, lengths, GRAVITY_M_S2)
    data, rng = model.createData(), np.random.default_rng(11)
    for _ in range(30):
        q, v, tau = rng.normal(size=(3, 3)) * (2.0, 2.0, 40.0)
        mass = pin.crba(model, data, q)
        assert np.allclose(mass_matrix(lengths, GRAVITY_M_S2, pi_rb, q), np.triu(mass) + np.triu(mass, 1).T,
                           rtol=0, atol=1e-12)
        assert np.allclose(forward_dynamics(lengths, GRAVITY_M_S2, pi_rb, q, v, tau), pin.aba(model, data, q, v, tau),
                           rtol=1e-11, atol=1e-11)


def test_a_model_the_planar_regressor_cannot_express_is_refused(desc, model) -> None:
    tilted = model.copy()
    tilted.jointPlacements[2] = pin.SE3(pin.utils.rpyToMatrix(0.3, 0.0, 0.0), tilted.jointPlacements[2].translation)
    with pytest.raises(IdentificationError, match="not a planar chain"):
        identify(tilted, np.array(desc.arm.lengths_m), GRAVITY_M_S2)


def test_a_plant_step_takes_its_acceleration_from_pinocchio_aba(desc) -> None:
    """One semi-implicit Euler step: dv/dt = aba(q, v, J tau0 - F v) with tau0 from the cables' stretch."""
    from cdm_console.sim.cdsm.plant import CdsmPlant
    from cdm_console.sim.cdsm.plant_kernel import input_tensions

    plant = CdsmPlant(desc, desc.routing, 0.5, cable_stiffness=1e5, plant_step_s=1e-3)
    q0 = np.array([-2.4, 1.7, 0.8])
    plant.reset(q0, np.full(6, 300.0))
    plant.state.v[:] = (0.2, -0.1, 0.3)
    q, v, x, xd = (a.copy() for a in (plant.state.q, plant.state.v, plant.state.x, plant.state.xd))
    cables = desc.routing.evaluate(q, v, desc.arm.lengths_m)
    tension = input_tensions(cables.cable_lengths_m + x - plant.free_length, cables.cable_rates_m_s + xd,
                             plant.k, plant.c)
    expected = pin.aba(plant.model, plant.model.createData(), q, v, cables.jacobian @ tension - 0.5 * v)
    plant.advance(np.zeros(6), 1e-3)
    assert np.allclose((plant.state.v - v) / 1e-3, expected, rtol=1e-12, atol=1e-9)


def test_a_urdf_that_disagrees_with_the_robot_file_is_refused(tmp_path) -> None:
    import shutil

    from cdm_console.model.cdsm.description import ROBOT_DIR, load_description
    from cdm_console.model.robot_file import RobotFileError

    shutil.copytree(ROBOT_DIR, tmp_path / "robot")
    path = tmp_path / "robot" / "robot.yaml"
    path.write_text(path.read_text(encoding="utf-8").replace("5.0581", "5.5"), encoding="utf-8")
    with pytest.raises(RobotFileError, match=r"robot\.yaml: links\.link1: mass = 5\.5 .* disagrees with the URDF"):
        build_model(load_description(path))
