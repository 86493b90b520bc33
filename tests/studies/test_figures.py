"""A tuning study's figure draws whatever its runs returned, with no warning: the first row alone, run 0
failed (no reference line), every run failed, an objective of zero (no log scale), runs outside the
constraints."""

from __future__ import annotations

import math

import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg

from cdm_console.studies.report import figures
from cdm_console.studies.spec import Constraint, StudySpec, Tuning, validated

SPEC = validated(StudySpec("t", "tune", "lims_elbow", "exp1", "proposed", objective="mae_deg",
                           constraints=(Constraint.parse("tau_exceed_s == 0"),),
                           tuning=Tuning({"A": (300.0, 1500.0)}, 4, 1), seed=3))


def _row(run: int, mae: float, tau: float = 0.0, status: str = "ok") -> dict:
    return {"run": run, "status": status, "param.A": 700.0 + run, "metric.mae_deg": mae,
            "metric.tau_exceed_s": tau}


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize(("rows", "scale"), [
    ([_row(0, 5.763156033261726)], "linear"),
    ([_row(0, math.nan)], "linear"),
    ([_row(0, 0.0016, status="diverged"), _row(1, 0.002), _row(2, 0.003)], "log"),
    ([_row(0, math.nan), _row(1, math.nan), _row(2, math.nan)], "linear"),
    ([_row(0, 0.0), _row(1, 0.002)], "linear"),
    ([_row(0, 0.0016, tau=0.3), _row(1, 0.002, tau=0.1)], "log"),
    ([_row(2, 0.0017)], "linear"),
], ids=["the first row only", "run 0 failed", "run 0 diverged", "every run failed", "a zero objective", "none within",
        "no run 0"])
def test_the_tuning_figure_draws_every_outcome(rows: list[dict], scale: str) -> None:
    """The objective axis is logarithmic where the objectives drawn are positive and span a range, else linear
    (the first row's figure, one value, collapsed a log axis to zero height: divide by zero in matplotlib)."""
    (figure,) = figures(SPEC, rows, "mae_deg")
    FigureCanvasAgg(figure).draw()
    assert figure.axes[0].get_yscale() == scale
