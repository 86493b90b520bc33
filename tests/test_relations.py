"""Relations between parameters are declared once and checked by every ParamSet: --set, live changes,
robot-file presets and variants alike, on every robot."""

from __future__ import annotations

import pytest

from cdm_console.cli import main
from cdm_console.params import Param, ParamError, ParamSet, Relation
from cdm_console.registry import get_kit
from cdm_console.sim.param_changes import ParamChanges

LOW = Param("low", 1.0, "N", 0, 10, relations=(Relation(("low", "high"), lambda a, b: a < b, "low < high"),))
HIGH = Param("high", 5.0, "N", 0, 10)


def test_a_relation_is_checked_after_all_overrides_and_on_every_change() -> None:
    params = ParamSet.of([LOW, HIGH], {"low": 8.0, "high": 9.0})  # in either order
    with pytest.raises(ParamError, match=r"low = 9 N, high = 9 N: expected low < high"):
        params.set("low", 9.0)
    changes = ParamChanges(params)
    changes.request("low", 1.0)
    assert changes.request("high", 1.5) == 1.5  # against the waiting low = 1, not the stored 8
    with pytest.raises(ParamError, match="expected low < high"):
        changes.request("high", 0.5)
    assert ParamSet.of([HIGH]).as_dict() == {"high": 5.0}  # a relation needs all its parameters


def test_lims_reference_stays_within_reach() -> None:
    kit = get_kit("lims_elbow")
    with pytest.raises(ParamError, match=r"offset_deg = 70 deg, amplitude_deg = 30 deg.*within ±80 deg"):
        kit.build("exp1", "proposed", overrides={"offset_deg": 70, "amplitude_deg": 30})
    sim = kit.build("exp2", "proposed")
    with pytest.raises(ParamError, match="within ±80 deg"):
        sim.set_param("offset_deg", 79.0)  # sine: |offset| + |amplitude| = 84 deg


def test_zylon_run_length_is_bounded(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", "--robot", "zylon_6dof", "--set", "steps=50", "--set", "step_interval_s=600"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "<= 3600 s" in err[0]
