"""The Simulation face of the Zylon arm: kit, declared parameters, live changes, snapshot, drag, CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cdm_console.cli import main
from cdm_console.kits.zylon_6dof import KIT
from cdm_console.params import ParamError
from cdm_console.registry import get_kit

SHORT = {"hold_s": 1.0, "steps": 2, "step_interval_s": 2.0, "last_interval_s": 2.0}


def test_kit_is_registered_and_declares_unique_parameters() -> None:
    kit = get_kit("zylon_6dof")
    assert kit is KIT and kit.controllers == ("full_state",) and kit.experiments == ("random_steps",)
    names = [p.name for p in kit.declared_params("random_steps", "full_state")]
    assert len(names) == len(set(names))
    assert {f"kp3_{j}" for j in range(1, 7)} | {f"kp4_{j}" for j in range(1, 7)} | {"seed", "expert_gains"} <= set(
        names
    )
    assert kit.variants("random_steps") == [{}, {"cable_draw": True}, {"sensing": "sampled"}]
    assert kit.paper_values("random_steps", "full_state", {}) == {}
    assert kit.experiment("random_steps")["controllers"] == ["full_state"]
    with pytest.raises(ValueError, match="unknown experiment"):
        kit.build("exp1", "full_state")
    with pytest.raises(ValueError, match="unknown calibration"):
        kit.build("random_steps", "full_state", calibration="oracle")


def test_out_of_range_values_are_refused_naming_the_range() -> None:
    with pytest.raises(ParamError, match=r"kp3_1 = 0 is out of range \[0.001, 20\]"):
        KIT.build("random_steps", "full_state", overrides={"kp3_1": 0.0})
    sim = KIT.build("random_steps", "full_state")
    with pytest.raises(ParamError, match="kp4_6"):
        sim.set_param("kp4_6", -1.0)


def test_live_gain_change_applies_next_tick_keeps_46_and_starts_a_v_segment() -> None:
    sim = KIT.build("random_steps", "full_state", overrides=SHORT)
    for _ in range(150):
        sim.step()
    before = sim.gains.kp1.copy()
    sim.set_param("kp3_2", 2.5)
    assert sim.gains.kp3[1] == 1.0  # queued, not applied yet
    segments = len(sim.v_start)
    sim.step()
    assert sim.gains.kp3[1] == 2.5 and sim.param_changes() == [(1.5, "kp3_2", 2.5)]
    assert sim.gains.kp1[1] == pytest.approx(before[1] - sim.nominal.p[1] * 1.5, rel=1e-12)  # (46) follows
    assert sim.check.satisfies_46 and len(sim.v_start) == segments + 1
    while sim.t < sim.duration_s - 1e-9:
        sim.step()
    m = sim.metrics()
    assert m["gains_satisfy_46"] is True and m["v_increase_max"] < 1e-9


def test_snapshot_plots_and_record_fit_together() -> None:
    sim = KIT.build("random_steps", "full_state", overrides=SHORT)
    for _ in range(120):
        sim.step()
    snap = sim.snapshot()
    assert list(snap.joint_angles_rad) == [f"joint_{j}" for j in range(1, 7)]
    assert len(snap.cables) == 12 and all(c.points_world_m.shape[1] == 3 for c in snap.cables)
    assert snap.cables[-1].points_world_m.shape[0] == 7  # actuator, five joints passed, pulley 6
    for spec in sim.plot_specs():
        assert set(spec.signals) <= set(snap.signals)
    # Cable halves share the net force: T_upper − T_lower = ΔF = k1 σ1.
    delta_f = sim.plant.net_force_n(sim.x.sigma1)
    upper, lower = snap.cables[0], snap.cables[1]
    assert upper.tension_n - lower.tension_n == pytest.approx(delta_f[0], rel=1e-12)
    rec = sim.record(100)
    assert len(rec["t"]) == 21 and set(rec) == set(sim.metadata()["column_units"])
    assert rec["t"][-1] == pytest.approx(1.2)
    np.testing.assert_allclose(snap.tip_world_m, sim.arm.chain_points(sim.x.q)[-1])


def test_drag_pulls_the_tip_toward_the_handle() -> None:
    free = KIT.build("random_steps", "full_state", overrides=SHORT)
    pulled = KIT.build("random_steps", "full_state", overrides=SHORT)
    tip = pulled.snapshot().tip_world_m
    pulled.drag(tip + np.array([0.0, 0.0, 0.5]))
    for _ in range(50):
        free.step()
        pulled.step()
    rise = pulled.snapshot().tip_world_m[2] - free.snapshot().tip_world_m[2]
    assert rise > 1e-5
    pulled.drag(None)
    pulled.step()
    assert np.all(pulled.integrator.external_torque_nm == 0.0)


def test_cli_run_prints_the_five_metrics(capsys: pytest.CaptureFixture[str]) -> None:
    args = ["run", "--robot", "zylon_6dof", "--experiment", "random_steps", "--controller", "full_state", "--json"]
    for name, value in SHORT.items():
        args += ["--set", f"{name}={value}"]
    assert main(args) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["robot"] == "zylon_6dof" and result["sim_seconds"] == pytest.approx(5.0)
    assert set(result["metrics"]) == {
        "final_err_max_rad", "settling_time_max_s", "overshoot_max_rad", "v_increase_max", "gains_satisfy_46"
    }
