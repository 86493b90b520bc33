"""The CDSM's safe envelope: tensions outside [T_min, T_max] by the robot file's margin raise an alarm,
a runaway tension or a non-finite state stops the run with its reason, and T_min < T_max is enforced."""

from __future__ import annotations

import numpy as np
import pytest

from cdm_console.params import ParamError
from cdm_console.sim.cdsm.simulation import CdsmSimulation

from .conftest import finished_run


@pytest.mark.parametrize("controller", ["theorem1", "theorem2", "pid"])
def test_default_runs_stay_inside_the_envelope(controller: str, desc) -> None:
    """The margin in robot.yaml is what its source says: every default run keeps within 51 N of the bounds."""
    rec = finished_run(controller).record()
    tensions = np.stack([rec[f"truth.tension{i}"] for i in range(1, 7)])
    assert tensions.min() > desc.t_min - 51.0 and tensions.max() < desc.t_max + 51.0
    assert desc.tension_alarm_margin > 51.0


def test_a_tension_outside_the_envelope_raises_an_alarm(desc) -> None:
    sim = CdsmSimulation("theorem1")
    sim.step()
    assert not sim.snapshot().alarms
    sim.plant.tension[2] = desc.t_max + desc.tension_alarm_margin + 1.0
    sim.plant.tension[4] = 0.0
    alarms = sim.snapshot().alarms
    assert any(a.startswith("cable3 tension") and "outside [T_min, T_max]" in a for a in alarms), alarms
    assert "cable5 slack" in alarms


def test_a_runaway_tension_stops_the_run_with_its_reason() -> None:
    """A band too narrow for the distribution (T_min = 400, T_max = 450 N): tensions run away and the run stops."""
    sim = CdsmSimulation("theorem1", {"T_min": 400, "T_max": 450})
    while sim.health.ok and sim.t < sim.duration_s:
        sim.step()
    assert not sim.health.ok
    assert "tension" in sim.health.reason and "above 2 x T_max = 900 N" in sim.health.reason
    assert sim.health.events == [sim.health.reason] and sim.health.reason in sim.snapshot().alarms
    t = sim.t
    sim.step()
    assert sim.t == t  # stopped


def test_t_min_below_t_max_everywhere() -> None:
    with pytest.raises(ParamError, match="T_min = 500 N, T_max = 100 N: expected T_min < T_max"):
        CdsmSimulation("theorem1", {"T_min": 500, "T_max": 100})
    sim = CdsmSimulation("theorem1", {"T_max": "200", "T_min": "150"})  # order of --set does not matter
    assert (sim.params["T_min"], sim.params["T_max"]) == (150.0, 200.0)
    sim.set_param("T_max", 400.0)
    assert sim.set_param("T_min", 300.0) == 300.0  # checked against the change still waiting for its tick
    with pytest.raises(ParamError, match="expected T_min < T_max"):
        sim.set_param("T_max", 250.0)
