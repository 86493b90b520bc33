"""The runtime: pacing, pause/step/reset, live parameter changes, drag, divergence and run results."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from cdm_console.console.runtime import Runtime
from cdm_console.params import ParamError
from cdm_console.registry import get_kit

from .conftest import load_kit, wait_until


def test_step_once_advances_exactly_one_tick(runtime: Runtime) -> None:
    runtime.step_once()
    assert runtime.sim is not None
    assert runtime.sim.t == pytest.approx(runtime.sim.control_dt)
    assert runtime.paused


def test_tau_m_change_is_the_bound_on_the_next_tick(runtime: Runtime) -> None:
    sim = runtime.sim
    assert sim is not None
    runtime.set_param("shape", "hold")
    runtime.request_drag(np.array([0.0, 0.0, -0.4]))  # a strong pull: the PD torque saturates
    for _ in range(300):
        runtime.step_once()
    assert abs(sim.tau) == pytest.approx(5.0)
    runtime.set_param("tau_m", 2.5)
    assert abs(sim.tau) == pytest.approx(5.0)  # queued, not yet applied
    runtime.step_once()
    assert abs(sim.tau) == pytest.approx(2.5)
    assert sim.param_changes()[-1][1:] == ("tau_m", 2.5)


def test_out_of_range_value_is_refused_and_nothing_changes(runtime: Runtime) -> None:
    with pytest.raises(ParamError, match=r"\[0.5, 20\] N·m"):
        runtime.set_param("tau_m", 99.0)
    runtime.step_once()
    assert runtime.sim is not None and runtime.sim.params["tau_m"] == 5.0


def test_pause_stops_sim_time_and_resume_restarts_it(runtime: Runtime) -> None:
    runtime.paused = False
    runtime.start()
    wait_until(lambda: runtime.status().t > 0.05)
    runtime.pause()
    t_paused = runtime.status().t
    passes = runtime.passes
    wait_until(lambda: runtime.passes >= passes + 3)  # the run thread looked at the clock again, and again
    assert runtime.status().t == t_paused
    runtime.resume()
    wait_until(lambda: runtime.status().t > t_paused + 0.05)


def test_sim_never_runs_ahead_of_the_wall_clock(runtime: Runtime) -> None:
    runtime.set_speed(2.0)
    start = time.perf_counter()
    runtime.paused = False
    runtime.start()
    wait_until(lambda: runtime.status().t > 0.3)
    runtime.pause()
    elapsed = time.perf_counter() - start
    assert runtime.status().t <= 2.0 * elapsed + 0.01


def test_max_speed_steps_a_batch_without_waiting(runtime: Runtime) -> None:
    runtime.set_speed(None)
    runtime.paused = False
    with runtime.lock:
        runtime._advance()
    assert runtime.status().ticks > 10


def test_reset_returns_to_zero_and_clears_the_plots(runtime: Runtime) -> None:
    for _ in range(50):
        runtime.step_once()
    assert len(runtime.history) > 1
    runtime.reset()
    assert runtime.status().t == 0.0
    assert len(runtime.history) == 1


def test_divergence_pauses_with_the_reason_and_reset_recovers(runtime: Runtime) -> None:
    runtime.set_param("damping_scale", -5.0)
    runtime.paused = False
    runtime.start()
    wait_until(lambda: runtime.status().fault)
    status = runtime.status()
    assert status.paused and ("diverged" in status.fault or "not finite" in status.fault)
    runtime.set_param("damping_scale", 1.0)
    runtime.reset()
    assert not runtime.status().fault


def test_a_step_that_raises_stops_the_run_not_the_thread(runtime: Runtime, monkeypatch: pytest.MonkeyPatch) -> None:
    def broken() -> None:
        raise FloatingPointError("matrix is singular")

    assert runtime.sim is not None
    monkeypatch.setattr(runtime.sim, "step", broken)
    runtime.paused = False
    runtime.start()
    wait_until(lambda: runtime.status().fault)
    assert "FloatingPointError: matrix is singular" in runtime.status().fault
    assert runtime._thread is not None and runtime._thread.is_alive()


def test_non_finite_signal_is_a_fault(runtime: Runtime, monkeypatch: pytest.MonkeyPatch) -> None:
    sim = runtime.sim
    assert sim is not None
    real = sim.snapshot

    def with_nan():
        snap = real()
        return type(snap)(**{**snap.__dict__, "signals": {**snap.signals, "tau_nm": math.nan}})

    monkeypatch.setattr(sim, "snapshot", with_nan)
    for _ in range(20):
        runtime.step_once()
    assert "tau_nm is not finite" in runtime.status().fault


def test_drag_pulls_the_link_from_the_next_tick(runtime: Runtime) -> None:
    sim = runtime.sim
    assert sim is not None
    runtime.set_param("shape", "hold")
    runtime.request_drag(np.array([0.0, 0.0, -0.3]))  # pull the tip downward: θ grows
    for _ in range(400):
        runtime.step_once()
    assert runtime.drag_target is not None
    assert sim.theta > 0.05
    runtime.request_drag(None)
    runtime.step_once()
    assert runtime.drag_target is None and sim._drag is None


def test_finished_run_shows_metrics_beside_the_paper(runtime: Runtime) -> None:
    runtime.load("pendulum", "track", "bounded", variant={"load_mass": 1.0})
    runtime.set_speed(None)
    runtime.paused = False
    runtime.start()
    wait_until(lambda: runtime.status().finished)
    result = runtime.result
    assert result is not None
    assert result.paper == {"mae_deg": 1.5}
    assert result.metrics["mae_deg"] > 0.0 and result.changed == {}


def test_a_hand_built_run_matching_a_variant_gets_its_paper_values(runtime: Runtime) -> None:
    runtime.set_speed(None)
    runtime.paused = False
    runtime.start()
    wait_until(lambda: runtime.status().finished)
    assert runtime.result is not None and runtime.result.paper == {"mae_deg": 0.5}


def test_a_changed_run_says_it_is_not_the_papers_condition(runtime: Runtime) -> None:
    runtime.set_param("kp", 60.0)
    runtime.set_speed(None)
    runtime.paused = False
    runtime.start()
    wait_until(lambda: runtime.status().finished)
    assert runtime.result is not None and runtime.result.changed == {"kp": 60.0}


def test_switching_controller_keeps_the_operators_changes(runtime: Runtime) -> None:
    runtime.set_param("load_mass", 1.5)
    runtime.step_once()
    runtime.switch(controller="pd")
    assert runtime.sim is not None
    assert runtime.sim.controller_name == "pd"
    assert runtime.sim.params["load_mass"] == 1.5
    assert "tau_m" not in runtime.sim.params
    runtime.switch(controller="bounded")  # and back: still the operator's value
    assert runtime.sim.params["load_mass"] == 1.5
    runtime.switch(experiment="comply")
    assert runtime.sim.params["load_mass"] == 0.0


def test_switching_robot_uses_that_robots_defaults() -> None:
    rt = Runtime(load_kit)
    rt.load("pendulum", "comply", "pd")
    rt.switch(robot="pendulum2")
    assert rt.spec is not None and rt.spec.robot == "pendulum2"
    assert (rt.spec.experiment, rt.spec.controller) == ("track", "bounded")


def test_unknown_experiment_is_refused_and_the_run_kept(runtime: Runtime) -> None:
    layout = runtime.layout
    with pytest.raises(ValueError, match="available: track, comply"):
        runtime.load("pendulum", "nope", "bounded")
    assert runtime.layout == layout


def test_reset_accepts_a_snapshot_with_nothing_recorded_yet(runtime: Runtime, monkeypatch: pytest.MonkeyPatch) -> None:
    sim = runtime.sim
    assert sim is not None
    real = sim.snapshot

    def nan_before_first_tick():
        snap = real()
        if sim.t > 0.0:
            return snap
        return type(snap)(**{**snap.__dict__, "signals": {**snap.signals, "theta_deg": math.nan}})

    monkeypatch.setattr(sim, "snapshot", nan_before_first_tick)
    runtime.reset()
    for _ in range(20):
        runtime.step_once()
    assert not runtime.status().fault


def test_the_hand_follows_a_jumping_pointer_smoothly_and_lets_go_at_once(runtime: Runtime) -> None:
    sim = runtime.sim
    assert sim is not None
    start, jump = np.array([0.2, 0.0, 0.0]), np.array([0.2, 0.0, -0.1])
    runtime.request_drag(start)
    runtime.step_once()
    assert np.allclose(sim._drag, start)  # the grab itself is where the pointer is
    runtime.request_drag(jump)
    runtime.step_once()
    assert np.allclose(sim._drag, start + (jump - start) * 0.001 / 0.05)  # one tick of a 50 ms lag
    for _ in range(400):  # 8 time constants
        runtime.step_once()
    assert np.allclose(sim._drag, jump, atol=1e-4)
    runtime.request_drag(None)
    runtime.step_once()
    assert sim._drag is None


def test_a_loaded_run_starts_at_zero_with_nothing_recorded(runtime: Runtime) -> None:
    assert runtime.sim is not None
    assert runtime.sim.t == 0.0 and runtime.sim.record() == {} and runtime.sim.param_changes() == []
    assert runtime.status().ticks == 0


def test_a_result_belongs_to_the_robot_it_was_run_on(runtime: Runtime) -> None:
    runtime.loop_at_end = False
    runtime.set_speed(None)
    runtime.paused = False
    runtime.start()
    wait_until(lambda: runtime.result is not None)
    runtime.switch(experiment="track")  # same robot: the table stays
    assert runtime.result is not None
    runtime.switch(robot="pendulum2")
    assert runtime.result is None


def test_the_run_thread_batches_ticks_yet_records_what_tick_by_tick_stepping_records() -> None:
    """At 1x the run thread steps the LIMS run through `step_many` between samples (compiled where it
    can): the recorded run equals a fresh one stepped tick by tick, and the history has every sample."""
    rt = Runtime()
    rt.load("lims_elbow")
    rt.start()
    try:
        wait_until(lambda: rt.status().ticks >= 400)
        rt.pause()  # (under the lock: no batch is half done)
    finally:
        rt.stop()
    sim, kit = rt.sim, get_kit("lims_elbow")
    assert sim is not None and rt.spec is not None
    fresh = kit.build(rt.spec.experiment, rt.spec.controller)
    for _ in range(round(sim.t / sim.control_dt)):
        fresh.step()
    a, b = sim.record(), fresh.record()
    assert a.keys() == b.keys() and len(a["t"]) >= 400
    assert rt.passes < rt.status().ticks / 5  # many ticks per wake-up
    assert all(np.array_equal(a[c], b[c], equal_nan=True) for c in a)
    t = rt.history.window(["theta_deg"], 1e9, 10**6)[0]
    assert np.allclose(np.diff(t), 0.01, atol=1e-9)  # one sample every 10 ms of sim time, none lost


def test_a_run_that_starts_over_inside_a_batch_keeps_its_clock(runtime: Runtime) -> None:
    """Loop at end at a speed where the whole run is under 0.2 s of wall time: the batch that reaches the end
    restarts the run (and its clock) without lagging behind; the thread must still pace the new run, not fail."""
    runtime.loop_at_end = True
    runtime.set_speed(20.0)
    runtime._batch_budget_s = 60.0  # the batch reaches the end however loaded the machine
    sim = runtime.sim
    assert sim is not None
    with runtime.lock:
        while sim.t < sim.duration_s - 0.006:
            assert runtime._tick()
        runtime.paused = False
        runtime._anchor = (time.perf_counter() - 0.0006, sim.t)  # the run's last ticks are due now
        delay = runtime._advance()
    assert sim.t == 0.0 and runtime.status().ticks == round(sim.duration_s / sim.control_dt)  # it started over
    assert 0.0 <= delay <= runtime._pace_period_s and runtime._anchor is not None
