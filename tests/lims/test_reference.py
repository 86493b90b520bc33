"""The benchmark yardstick (bench/reference.py) is the same plant: its Exp 1 MAE equals the console's.

The yardstick shares no code with the simulation (Appendix closed forms instead of Pinocchio, its
own cable, drive, RK4 and controller), so agreement checks both.
"""

from __future__ import annotations

import pytest

from cdm_console.bench.reference import exp1_loop

from .conftest import run


@pytest.mark.slow
def test_independent_reference_reproduces_exp1(description) -> None:
    reference = exp1_loop(description)
    assert reference["sim_s"] == 18.0
    # Both integrate the same equations at the same rates; only rounding orders differ, which the
    # sliding-mode differentiator amplifies to ~1e-5 relative in the MAE.
    assert reference["mae_deg"] == pytest.approx(run("exp1", "proposed", load_kg=0.0)["mae_deg"], rel=1e-4)
