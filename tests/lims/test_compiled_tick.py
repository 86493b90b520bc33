"""The compiled tick (built-in controllers) agrees with the Python tick, the reference, to 1e-12.

Every experiment with every controller it compares runs twice: tick by tick through
`LimsSimulation.step` (the readable Python controllers), and in one `step_many` call (the compiled
tick); every recorded column, the metrics and the controllers' states must agree. The sliding-mode
differentiator amplifies any rounding difference, so agreement here means the same arithmetic.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from cdm_console.control.lims import compiled
from cdm_console.control.lims.proposed import ProposedController
from cdm_console.kits.lims_elbow import KIT
from cdm_console.sim.lims.simulation import LimsSimulation
from cdm_console.tables import table_jobs

TOLERANCE = 1e-12
FIRST_VARIANT = sorted({(e, c) for e, c, v in table_jobs(KIT) if v == KIT.variants(e)[0]})
#: Every non-ideality on at once (quantised encoders and tension sensors, friction, a delay).
NON_IDEAL = {"joint_encoder_bits": 24, "motor_encoder_counts": 42000, "tension_resolution_n": 0.01,
             "joint_coulomb_nm": 0.01, "motor_coulomb_nm": 0.005, "drive_delay_ms": 2}


def _python_ticks(sim: LimsSimulation, n: int) -> None:
    for _ in range(n):
        sim.step()


def _assert_same(a: LimsSimulation, b: LimsSimulation) -> None:
    assert a.recorder.length == b.recorder.length
    rows_a, rows_b = a.record(), b.record()
    for name, column in rows_a.items():
        scale = max(1.0, float(np.nanmax(np.abs(column), initial=0.0)))
        difference = np.abs(column - rows_b[name])
        assert np.array_equal(np.isnan(column), np.isnan(rows_b[name])), name
        assert float(np.nanmax(difference, initial=0.0)) <= TOLERANCE * scale, name
    assert a.t == b.t
    assert a.health.ok == b.health.ok


def _pair(experiment: str, controller: str, **overrides: Any) -> tuple[LimsSimulation, LimsSimulation]:
    variant = {**KIT.variants(experiment)[0], **overrides}
    return (KIT.build(experiment, controller, overrides=variant), KIT.build(experiment, controller, overrides=variant))


@pytest.mark.slow
@pytest.mark.parametrize(("experiment", "controller"), FIRST_VARIANT)
def test_compiled_tick_reproduces_the_python_tick(experiment: str, controller: str) -> None:
    python, fast = _pair(experiment, controller)
    n = round(python.duration_s / python.control_dt)
    _python_ticks(python, n)
    fast.step_many(n)
    _assert_same(python, fast)
    assert python.metrics() == fast.metrics()


def test_non_idealities_and_handing_over_between_the_ticks() -> None:
    """Quantisation, friction and delay on; Python, compiled and Python ticks in turn equal Python alone."""
    python, mixed = _pair("exp2", "proposed", **NON_IDEAL)
    _python_ticks(python, 1500)
    _python_ticks(mixed, 300)
    mixed.step_many(900)
    _python_ticks(mixed, 300)
    _assert_same(python, mixed)
    assert python.controller.p_hat == mixed.controller.p_hat
    assert python.controller.setpoint.differentiator.z == mixed.controller.setpoint.differentiator.z


def test_a_plug_in_controller_takes_the_python_tick() -> None:
    """Anything but the built-in classes (here a subclass that changes the law) runs its own Python step."""

    class Louder(ProposedController):
        def step(self, measurement, reference, tau_m):  # type: ignore[no-untyped-def]
            return super().step(measurement, reference, 0.1 * tau_m)

    def build() -> LimsSimulation:
        base = KIT.build("exp1", "proposed")
        return LimsSimulation(base.description, Louder, "louder", "exp1", base.params, base.knowledge, 1.0)

    python, many = build(), build()
    _python_ticks(python, 500)
    many.step_many(500)
    _assert_same(python, many)
    assert compiled.pack(many.controller) is None
    assert np.max(np.abs(many.record()["command.sigma"])) <= 0.1 * many.params["tau_m"]
