"""Live parameter changes behave the same on every robot: refused at once, applied at the next tick, logged."""

from __future__ import annotations

import pytest

from cdm_console.params import Param, ParamError, ParamSet
from cdm_console.registry import get_kit, robot_names
from cdm_console.sim.param_changes import ParamChanges


def _changes() -> ParamChanges:
    return ParamChanges(ParamSet.of([Param("kp", 1.0, "N·m/rad", 0.0, 10.0, 0.1, "a gain", "gains")]))


def test_a_change_waits_for_the_tick_and_is_logged_at_its_time() -> None:
    changes = _changes()
    assert changes.request("kp", "2.5") == 2.5  # text from the command line is parsed
    assert changes.params["kp"] == 1.0 and changes.waiting() == [("kp", 2.5)]  # queued, not applied
    assert changes.apply(0.25) == [("kp", 2.5)]
    assert changes.params["kp"] == 2.5 and changes.log() == [(0.25, "kp", 2.5)]
    assert changes.apply(0.5) == []


def test_an_invalid_change_is_refused_with_its_range_and_queues_nothing() -> None:
    changes = _changes()
    with pytest.raises(ParamError, match=r"kp = 11 is out of range \[0, 10\]"):
        changes.request("kp", 11.0)
    assert changes.apply(0.1) == [] and changes.params["kp"] == 1.0


def test_a_reset_keeps_the_waiting_change_and_starts_a_new_log() -> None:
    changes = _changes()
    changes.request("kp", 3.0)
    changes.apply(1.0)
    changes.request("kp", 4.0)
    assert changes.restart() == [("kp", 4.0)]
    assert changes.params["kp"] == 4.0 and changes.log() == []


@pytest.mark.parametrize("robot", robot_names())
def test_every_robot_logs_live_changes_per_run(robot: str) -> None:
    kit = get_kit(robot)
    sim = kit.build(kit.default_experiment, kit.default_controller)
    live = next(p for p in sim.params.declarations.values() if p.live and p.kind == "float")
    sim.step()
    t = sim.t
    sim.set_param(live.name, live.default)
    assert sim.param_changes() == []
    sim.step()
    assert sim.param_changes() == [(t, live.name, live.default)]
    sim.set_param(live.name, live.default)
    sim.reset()
    assert sim.param_changes() == [] and sim.t == 0.0
