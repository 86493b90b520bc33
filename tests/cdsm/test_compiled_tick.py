"""The compiled CDSM tick is the Python tick, faster: every recorded column of every preset agrees to 1e-12
relative (in fact to the bit: the closed loop would turn any last-bit difference into a one-quantum load-cell
reading within seconds), live changes, divergence and plug-in controllers behave as in Python."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from cdm_console.control.cdsm import compiled, numpy_blas
from cdm_console.control.cdsm.high_level import Pid
from cdm_console.model.cdsm.description import load_description
from cdm_console.sim.cdsm.simulation import CdsmSimulation

SECONDS = 2.5
"""Long enough for the start transient, the adaptation and the first quantum flips of the load cells."""
PRESETS = [(name, {}) for name in load_description().presets] + [
    ("pid", {"pid_start": "holding"}), ("theorem2", {"capstan_model": "paid_out"})]
IDS = ["-".join([controller, *(f"{k}={v}" for k, v in overrides.items())]) for controller, overrides in PRESETS]
NUMPY_BLAS = pytest.mark.skipif(numpy_blas.addresses() is None, reason="numpy is not built on scipy-openblas64")
"""The compiled tick calls numpy's own scipy-openblas64; with another BLAS the Python tick runs (nothing to compare)."""


def _assert_same_record(python: CdsmSimulation, fast: CdsmSimulation) -> None:
    assert python.recorder.length == fast.recorder.length
    expected, got = python.record(), fast.record()
    for name, column in expected.items():
        np.testing.assert_allclose(got[name], column, rtol=1e-12, atol=0.0, equal_nan=True, err_msg=name)


def _python_ticks(sim: CdsmSimulation, n: int) -> None:
    for _ in range(n):
        sim.step()


@NUMPY_BLAS
@pytest.mark.parametrize(("controller", "overrides"), PRESETS, ids=IDS)
def test_compiled_ticks_reproduce_the_python_ticks(controller: str, overrides: dict[str, Any]) -> None:
    """Compiled calls, a few Python ticks between them, then compiled again: the record of a pure Python run."""
    python, fast = CdsmSimulation(controller, overrides), CdsmSimulation(controller, overrides)
    n = round(SECONDS / python.control_dt)
    _python_ticks(python, n)
    fast.step_many(n // 2)
    _python_ticks(fast, 5)  # the Python objects hold the compiled tick's state
    fast.step_many(n - n // 2 - 5)
    assert python.health.ok and fast.health.ok
    _assert_same_record(python, fast)
    assert python.t == fast.t


@NUMPY_BLAS
def test_a_live_change_takes_effect_at_the_next_compiled_call() -> None:
    python, fast = CdsmSimulation("theorem1"), CdsmSimulation("theorem1")
    _python_ticks(python, 100)
    fast.step_many(100)
    t_change = python.t
    for sim in (python, fast):
        sim.set_param("rho", 60.0)
        sim.set_param("T_max", 900.0)
    _python_ticks(python, 150)
    fast.step_many(150)
    _assert_same_record(python, fast)
    assert fast.param_changes() == python.param_changes() == [(t_change, "rho", 60.0), (t_change, "T_max", 900.0)]
    assert fast.high.gains["rho"] == 60.0


@NUMPY_BLAS
def test_a_diverging_compiled_run_stops_where_and_why_python_does() -> None:
    """T_min = 400, T_max = 450 N (tests/cdsm/test_envelope.py): the tensions run away."""
    python, fast = CdsmSimulation("theorem1", {"T_min": 400, "T_max": 450}), CdsmSimulation(
        "theorem1", {"T_min": 400, "T_max": 450})
    n = round(python.duration_s / python.control_dt)
    for _ in range(n):
        python.step()
        if not python.health.ok:
            break
    fast.step_many(n)
    assert not fast.health.ok and fast.health.reason == python.health.reason
    assert "above 2 x T_max = 900 N" in fast.health.reason and fast.health.events == [fast.health.reason]
    _assert_same_record(python, fast)


class _PluginPid(Pid):
    """A plug-in's controller: a subclass the compiled tick does not know."""


def test_a_plugin_controller_keeps_the_python_tick() -> None:
    python, plugin = CdsmSimulation("pid"), CdsmSimulation("pid")
    plugin.high = _PluginPid(plugin.high.gains)
    python.high = _PluginPid(python.high.gains)
    assert compiled.pack(plugin.high, plugin.low, plugin.distributor) is None
    _python_ticks(python, 50)
    plugin.step_many(50)
    _assert_same_record(python, plugin)


@NUMPY_BLAS
def test_the_kernels_library_calls_are_numpys_operations_to_the_bit() -> None:
    """svd, the products the distribution and the laws use, and solve, on random data (singular included)."""
    fns, rng = numpy_blas.addresses(), np.random.default_rng(7)
    lwork = numpy_blas.svd_workspace(fns, 3, 6)
    for _ in range(100):
        jac = rng.standard_normal((3, 6)) * 10.0 ** rng.uniform(-3, 3)
        u, s, vt = np.linalg.svd(jac)
        got = numpy_blas.svd(fns, jac, lwork)
        assert got[3] and all(np.array_equal(a, b) for a, b in zip(got[:3], (u, s, vt), strict=True))
        w, out3, out6 = rng.standard_normal(3), np.empty(3), np.empty(6)
        numpy_blas.matvec_transposed(fns, u, w, out3)
        numpy_blas.matvec_transposed(fns, vt[:3], w, out6)
        assert np.array_equal(out3, u.T @ w) and np.array_equal(out6, vt[:3].T @ w)
        faces = np.ascontiguousarray(np.vstack([-vt[3:].T, vt[3:].T]))
        out12 = np.empty(12)
        numpy_blas.matvec(fns, faces, w, out12)
        assert np.array_equal(out12, faces @ w) and numpy_blas.dot(fns, w, w) == w @ w
        for size in (1, 2, 3):
            a_s = faces[rng.choice(12, size, replace=False)]
            gram = np.empty((size, size))
            numpy_blas.gram(fns, a_s, gram)
            assert np.array_equal(gram, a_s @ a_s.T)
            rhs = rng.standard_normal(size)
            nu, ok = numpy_blas.solve(fns, gram, rhs)
            try:
                expected = np.linalg.solve(gram, rhs)
            except np.linalg.LinAlgError:
                assert not ok
                continue
            assert ok and np.array_equal(nu, expected)
            numpy_blas.matvec_transposed(fns, -a_s, nu, out3)
            assert np.array_equal(out3, -a_s.T @ nu)


@NUMPY_BLAS
def test_a_tick_numpy_refuses_is_handed_to_the_python_tick() -> None:
    """A NaN joint angle (set by hand: the divergence check stops real runs first) makes numpy's SVD raise:
    the compiled call does nothing of that tick and `step` raises exactly as the Python tick does."""
    python, fast = CdsmSimulation("theorem1"), CdsmSimulation("theorem1")
    _python_ticks(python, 10)
    fast.step_many(10)
    for sim in (python, fast):
        sim.plant.state.q[0] = np.nan
    with pytest.raises(np.linalg.LinAlgError, match="SVD did not converge"):
        python.step()
    with pytest.raises(np.linalg.LinAlgError, match="SVD did not converge"):
        fast.step_many(5)
    _assert_same_record(python, fast)
