"""Tension distribution (eq. 17): exact wrench, bounds, least norm (KKT), infeasibility, warm start."""

from __future__ import annotations

import numpy as np
from scipy.optimize import linprog

from cdm_console.control.cdsm.distribution import TensionDistributor, null_space


def _random_case(desc, rng):
    q = np.array([-2.5, 1.7, 0.8]) + rng.normal(0, 0.4, 3)
    jac = desc.routing.evaluate(q, rng.normal(0, 0.2, 3), desc.arm.lengths_m).jacobian
    return jac, rng.normal(0, 15, 3)


def _exists(jac, wrench, t_min, t_max) -> bool:
    """Whether any t_min <= tau <= t_max gives J tau = wrench (linear feasibility)."""
    return linprog(np.zeros(6), A_eq=jac, b_eq=wrench, bounds=[(t_min, t_max)] * 6).status == 0


def test_tensions_produce_the_wrench_within_bounds_at_random_configurations(desc) -> None:
    rng, dist = np.random.default_rng(11), TensionDistributor()
    counts = {True: 0, False: 0}
    for _ in range(300):
        jac, wrench = _random_case(desc, rng)
        t_min, t_max = rng.uniform(5, 100), rng.uniform(400, 1500)
        sol = dist.solve(jac, wrench, t_min, t_max)
        assert (sol.tensions >= t_min - 1e-9).all() and (sol.tensions <= t_max + 1e-9).all()
        assert sol.feasible == _exists(jac, wrench, t_min, t_max)
        counts[sol.feasible] += 1
        if sol.feasible:
            assert np.allclose(jac @ sol.tensions, wrench, atol=1e-8)
            assert np.allclose(sol.tensions, np.linalg.pinv(jac) @ wrench + null_space(jac) @ sol.null_weights)
    assert counts[True] > 100 and counts[False] > 10  # both branches exercised


def test_solution_satisfies_the_least_norm_kkt_conditions(desc) -> None:
    """tau - J^T y = nu_lo - nu_hi with nu >= 0: zero on free cables, >= 0 at T_min, <= 0 at T_max."""
    rng, dist = np.random.default_rng(12), TensionDistributor()
    checked = 0
    for _ in range(200):
        jac, wrench = _random_case(desc, rng)
        t_min, t_max = 50.0, 600.0
        sol = dist.solve(jac, wrench, t_min, t_max)
        if not sol.feasible:
            continue
        tau = sol.tensions
        free = (tau > t_min + 1e-7) & (tau < t_max - 1e-7)
        y = np.linalg.lstsq(jac[:, free].T, tau[free], rcond=None)[0] if free.any() else \
            np.linalg.lstsq(jac.T, tau, rcond=None)[0]
        residual = tau - jac.T @ y
        assert np.abs(residual[free]).max(initial=0.0) < 1e-6
        assert (residual[tau <= t_min + 1e-7] >= -1e-6).all()
        assert (residual[tau >= t_max - 1e-7] <= 1e-6).all()
        checked += 1
    assert checked > 100


def test_infeasible_wrench_is_flagged_and_clipped(desc) -> None:
    jac, _ = _random_case(desc, np.random.default_rng(13))
    sol = TensionDistributor().solve(jac, np.array([5000.0, 0.0, 0.0]), 20.0, 300.0)
    assert not sol.feasible
    assert (sol.tensions >= 20.0).all() and (sol.tensions <= 300.0).all()


def test_warm_start_gives_the_same_answer_as_a_cold_start(desc) -> None:
    rng, warm = np.random.default_rng(14), TensionDistributor()
    for _ in range(100):
        jac, wrench = _random_case(desc, rng)
        cold = TensionDistributor().solve(jac, wrench, 50.0, 1500.0)
        assert np.allclose(warm.solve(jac, wrench, 50.0, 1500.0).tensions, cold.tensions, atol=1e-9)


def test_an_infeasible_wrench_does_not_jump_with_round_off(desc) -> None:
    """Round-off (which differs between BLAS kernels and CPUs) moves the answer by round-off only.

    When no lambda can relieve the worst cable, every candidate shares the largest violation; the
    ranking's ties must be broken by the next measure, not by the last bits of the SVD.
    """
    rng, dist = np.random.default_rng(13), TensionDistributor()
    infeasible = 0
    for _ in range(300):
        jac, wrench = _random_case(desc, rng)
        wrench = wrench * 20
        sol = dist.solve(jac, wrench, 100.0, 1500.0)
        if sol.feasible:
            continue
        infeasible += 1
        nudged = jac * (1 + 1e-14 * rng.standard_normal(jac.shape))
        again = TensionDistributor().solve(nudged, wrench, 100.0, 1500.0)
        assert np.abs(again.tensions - sol.tensions).max() < 1e-6
    assert infeasible > 50
