"""The running simulation and the thread that advances it, paced to wall clock × speed.

`Runtime` owns one `Simulation` at a time. Every access to it — from the sim thread, from GUI
callbacks, from the render loop — holds `Runtime.lock`. The sim thread steps control ticks in
short batches so a GUI callback never waits more than a few milliseconds for the lock: up to the
next plot sample in one `step_many` call where the simulation offers one (compiled for the LIMS
and CDSM built-in controllers), tick by tick while the operator's hand moves the tip; between
batches it sleeps until the next samples are due (at most `pace_period_s`). A step that raises,
a simulation that reports divergence, or a signal that turns non-finite pauses the run and
records why: the server keeps serving.
"""

from __future__ import annotations

import contextlib
import math
import sys
import threading
import time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cdm_console.console.change_authors import ChangeAuthors
from cdm_console.console.history import SignalHistory
from cdm_console.console.results import RunResult, score
from cdm_console.params import require_choice
from cdm_console.registry import RobotKit, get_kit
from cdm_console.sim.numba_cache import cold_cache_note
from cdm_console.sim.runner import first_ticks
from cdm_console.sim.simulation import Simulation, Snapshot


@dataclass(frozen=True)
class RunSpec:
    """What the current run was built from."""

    robot: str
    experiment: str
    controller: str
    overrides: dict[str, Any] = field(default_factory=dict)
    variant: dict[str, Any] = field(default_factory=dict)
    """The paper's variant this run reproduces (a preset), or {} for a hand-built run."""


@dataclass(frozen=True)
class RunStatus:
    """A consistent copy of the runtime's state for the status and run panels."""

    t: float
    duration_s: float
    paused: bool
    finished: bool
    fault: str
    speed: float | None
    achieved_speed: float
    ticks: int
    tick_cost_us: float
    lagging: bool
    last_latency_s: float | None
    alarms: tuple[str, ...]
    drag_force_n: float | None
    """Magnitude of the force the drag spring applies on the tip (None while nothing pulls)."""


class Runtime:
    """One simulation, its sim thread, its signal history and one lock around all of it."""

    def __init__(
        self,
        kit_loader: Callable[[str], RobotKit] = get_kit,
        *,
        sample_dt_s: float = 0.01,
        min_sample_wall_s: float = 0.004,
        pace_period_s: float = 0.02,
        batch_budget_s: float = 0.008,
        hand_time_constant_s: float = 0.05,
        max_pull_m: float = 1.0,
    ) -> None:
        self.lock = threading.RLock()
        self._kit_loader = kit_loader
        self._sample_dt_s = sample_dt_s
        self._min_sample_wall_s = min_sample_wall_s
        self._pace_period_s = pace_period_s
        self._batch_budget_s = batch_budget_s
        self._hand_time_constant_s = hand_time_constant_s
        self._max_pull_m = max_pull_m
        self.kit: RobotKit | None = None
        self.sim: Simulation | None = None
        self.spec: RunSpec | None = None
        self.history = SignalHistory(())
        self.frame: Snapshot | None = None
        self.result: RunResult | None = None
        self.version = 0
        """Bumped whenever anything drawn changes (a new frame, pause, fault): the render dirty flag."""
        self.layout = 0
        """Bumped whenever a new run is built: panels that depend on its parameters rebuild."""
        self.epoch = 0
        """Bumped whenever sim time starts again (a new run, a reset, a loop): the plots start new charts."""
        self.paused = False
        self.finished = False
        self.fault = ""
        self.loop_at_end = False
        self.speed: float | None = 1.0
        self.authors = ChangeAuthors()
        """Who asked for each logged parameter change of the current run."""
        self.calibrations: dict[str, str] = {}
        """Robot -> knowledge mode for its next build (`kit.build(calibration=...)`); "none" if absent."""
        self.drag_target: np.ndarray | None = None
        """Where the operator's pointer pulls the tip (None: not pulling)."""
        self._hand: np.ndarray | None = None
        self._drag_pending: tuple[np.ndarray | None] | None = None
        self._anchor: tuple[float, float] | None = None
        self._last_sample = (-math.inf, -math.inf)
        self._ticks = 0
        self.passes = 0
        """How many times the run thread has looked at the clock (paused or not): one that stands still is seen to."""
        self._tick_cost_s = 0.0
        self._rate_mark = (0.0, 0.0)
        self._achieved_speed = 0.0
        self._lagging = False
        self._pending_change: tuple[float, int] | None = None
        self._last_latency_s: float | None = None
        self._stop = threading.Event()
        self._wake = threading.Event()
        self._thread: threading.Thread | None = None

    # ----------------------------------------------------------------- building runs

    def load(
        self,
        robot: str,
        experiment: str | None = None,
        controller: str | None = None,
        *,
        overrides: Mapping[str, Any] | None = None,
        variant: Mapping[str, Any] | None = None,
    ) -> None:
        """Build a new run and swap it in (the old one is dropped); raises on invalid choices.

        An experiment or controller not given is the robot's default.
        """
        kit = self._kit_loader(robot)
        experiment = experiment or kit.default_experiment
        controller = controller or kit.default_controller
        require_choice("experiment", experiment, kit.experiments)
        require_choice("controller", controller, kit.controllers)
        merged = {**(variant or {}), **(overrides or {})}
        sim = kit.build(experiment, controller, overrides=merged, calibration=self.calibrations.get(robot, "none"))
        _warm_up(sim)
        spec = RunSpec(robot, experiment, controller, dict(overrides or {}), dict(variant or {}))
        names = [name for plot in sim.plot_specs() for name in plot.signals]
        first = sim.snapshot()
        with self.lock:
            if self.kit is None or self.kit.name != kit.name:
                self.result = None  # the last result belongs to the robot it was run on
            self.kit, self.sim, self.spec = kit, sim, spec
            self.authors = ChangeAuthors()
            self.history = SignalHistory([*names, *first.signals])
            self._restart_clock()
            self._sample(first)
            self.layout += 1

    def switch(self, *, robot: str | None = None, experiment: str | None = None, controller: str | None = None) -> None:
        """Rebuild with a different robot, experiment or controller.

        Switching only the controller keeps every parameter the operator changed that the new
        run also declares (a load mass, a trajectory amplitude) and the paper's variant; a new
        experiment or robot starts from that experiment's own values.
        """
        with self.lock:
            if self.spec is None or self.sim is None:
                raise RuntimeError("no run loaded")
            spec = self.spec
            same_experiment = experiment in (None, spec.experiment)
            carried = self.changed_params() if same_experiment else {}
            variant = spec.variant if same_experiment else {}
        if robot not in (None, spec.robot):
            self.load(robot)
            return
        experiment = experiment or spec.experiment
        controller = controller or spec.controller
        declared = {p.name for p in self._kit_loader(spec.robot).declared_params(experiment, controller)}
        self.load(
            spec.robot, experiment, controller,
            overrides={name: value for name, value in carried.items() if name in declared},
            variant={name: value for name, value in variant.items() if name in declared},
        )

    def defaults(self) -> dict[str, Any]:
        """Each parameter's own value in this run: the paper's variant where it sets one, else the declaration's."""
        with self.lock:
            assert self.sim is not None and self.spec is not None
            variant = self.spec.variant
            return {name: variant.get(name, p.default) for name, p in self.sim.params.declarations.items()}

    def changed_params(self) -> dict[str, Any]:
        """Parameters whose value differs from the experiment's own (the operator's changes, carried or live)."""
        with self.lock:
            assert self.sim is not None
            defaults = self.defaults()
            return {name: value for name, value in self.sim.params.as_dict().items() if value != defaults[name]}

    def restore(self, names: Iterable[str], *, by: dict[str, Any] | None = None) -> dict[str, Any]:
        """Put these parameters back to their own values (as changes: live ones at the next tick); returns them."""
        with self.lock:
            assert self.sim is not None
            defaults, values = self.defaults(), self.sim.params.as_dict()
            restored = {name: defaults[name] for name in names if values[name] != defaults[name]}
            for name, value in restored.items():
                self.set_param(name, value, by=by)
            return restored

    # ----------------------------------------------------------------- thread

    def start(self) -> None:
        """Start the sim thread (idempotent)."""
        if self._thread is None:
            self._stop.clear()
            self._thread = threading.Thread(target=self._run, name="cdm-sim", daemon=True)
            self._thread.start()

    def stop(self) -> None:
        """Stop the sim thread and wait for it."""
        self._stop.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
            self._thread = None

    def _run(self) -> None:
        while not self._stop.is_set():
            with self.lock:
                delay = self._advance()
                self.passes += 1
            self._wake.wait(delay)
            self._wake.clear()

    def _advance(self) -> float:
        """Step the ticks that are due; return how long to sleep before the next batch."""
        sim = self.sim
        if sim is None or self.paused or self.finished or self.fault:
            self._anchor = None
            return 0.05
        now = time.perf_counter()
        if self._anchor is None:
            self._anchor = (now, sim.t)
            self._rate_mark = (now, sim.t)
        wall0, sim0 = self._anchor
        target = math.inf if self.speed is None else sim0 + (now - wall0) * self.speed
        deadline = now + self._batch_budget_s
        while sim.t + 0.5 * sim.control_dt <= target and self._tick(self._batch(sim, target)):
            if time.perf_counter() > deadline:
                break
        now = time.perf_counter()
        self._measure_rate(now, sim.t)
        if self.speed is None:
            return 0.0005
        # Falling more than 0.2 s (wall) behind: re-anchor instead of trying to catch up forever.
        self._lagging = (target - sim.t) / self.speed > 0.2
        if self._lagging or self._anchor is None:  # or the run started over in this batch (loop at end)
            self._anchor = (now, sim.t)
            return self._pace_period_s
        # Sleep until the ticks up to the last sample due within `pace_period_s` are due (the next tick if a
        # sample waits on the wall clock), at most `pace_period_s`: a waking thread pays for cold caches,
        # so it wakes once for a few samples and steps their ticks in one go.
        wall0, sim0 = self._anchor
        spacing = self._sample_spacing_s()
        samples = max(1, math.floor(self._pace_period_s * self.speed / spacing + 1e-9))
        due = max(self._last_sample[0] + samples * spacing, sim.t + sim.control_dt)
        return min(self._pace_period_s, max(0.0, wall0 + (due - sim0) / self.speed - now))

    def _sample_spacing_s(self) -> float:
        """Sim time between samples: `sample_dt_s`, or `min_sample_wall_s` of wall time at a speed that
        makes that longer (at max speed the wall clock decides, in `_tick`)."""
        return self._sample_dt_s if self.speed is None else max(self._sample_dt_s, self._min_sample_wall_s * self.speed)

    def _next_sample_t(self, sim: Simulation) -> float:
        """The sim time from which the next sample is due (half a tick early: t sums rounded steps)."""
        return self._last_sample[0] + self._sample_spacing_s() - 0.5 * sim.control_dt

    def _batch(self, sim: Simulation, target: float) -> int:
        """Ticks for one call: up to `target`, the next sample and the run's end; one while a hand pulls."""
        if self._hand is not None or self._drag_pending is not None or not hasattr(sim, "step_many"):
            return 1
        dt = sim.control_dt
        per_sample = max(1, round(self._sample_spacing_s() / dt))
        to_sample = math.ceil((self._next_sample_t(sim) - sim.t) / dt)
        if not 1 <= to_sample <= per_sample:  # due already (waiting on the wall clock), or no sample yet
            to_sample = per_sample
        to_target = math.floor((target - sim.t) / dt + 0.5) if math.isfinite(target) else per_sample
        to_end = math.ceil((sim.duration_s - 1e-9 - sim.t) / dt - 1e-6)
        return max(1, min(to_sample, to_target, to_end))

    def _measure_rate(self, now: float, t: float) -> None:
        wall_mark, sim_mark = self._rate_mark
        if t < sim_mark:  # the run started over inside this batch (loop at end): measure from its start
            self._rate_mark = (now, t)
            return
        if now - wall_mark >= 0.5:
            self._achieved_speed = (t - sim_mark) / (now - wall_mark)
            self._rate_mark = (now, t)

    def _tick(self, n: int = 1) -> bool:
        """n control ticks (one call of `step_many` when n > 1) plus their bookkeeping; False when the
        run must stop advancing."""
        sim = self.sim
        assert sim is not None
        start, t0 = time.perf_counter(), sim.t
        try:
            if n == 1:
                self._move_hand(sim)
                sim.step()
            else:
                sim.step_many(n)  # type: ignore[attr-defined]  # `_batch` checked that it has one
        except Exception as error:  # a broken model must pause the run, never kill the server
            self._fail(f"the simulation step raised {type(error).__name__}: {error}")
            return False
        done = max(1, round((sim.t - t0) / sim.control_dt))
        self._ticks += done
        self._tick_cost_s += 0.01 * ((time.perf_counter() - start) / done - self._tick_cost_s)
        if not sim.health.ok:
            self._fail(sim.health.reason or "the simulation reported divergence")
            return False
        self._note_latency()
        wall_last = self._last_sample[1]
        due = sim.t >= self._next_sample_t(sim) and (
            self.speed is not None or time.perf_counter() - wall_last >= self._min_sample_wall_s)
        if due and not self._sample_now():
            return False
        if sim.t >= sim.duration_s - 1e-9:
            self._finish()
            return False
        return True

    def _move_hand(self, sim: Simulation) -> None:
        """Let the hand follow the pointer through a first-order lag (`hand_time_constant_s`).

        A hand is not a step: the pointer arrives in jumps (about 20 Hz from the browser, slower
        from a loaded one), and a spring pulled in jumps kicks the link with force steps no
        operator's hand applies. Letting go is immediate.
        """
        if self._drag_pending is not None:
            (target,) = self._drag_pending
            self._drag_pending = None
            if target is None:
                self._hand = None
                sim.drag(None)
            elif self._hand is None:
                self._hand = target.copy()
            self.drag_target = target
        if self._hand is not None and self.drag_target is not None:
            self._hand += (self.drag_target - self._hand) * min(1.0, sim.control_dt / self._hand_time_constant_s)
            sim.drag(self._hand)

    def _note_latency(self) -> None:
        """Measure how long a parameter change waited for the first tick that applied it."""
        if self._pending_change is None:
            return
        requested_at, count = self._pending_change
        assert self.sim is not None
        if len(self.sim.param_changes()) > count:
            self._last_latency_s = time.perf_counter() - requested_at
            self._pending_change = None
        elif time.perf_counter() - requested_at > 2.0:
            self._pending_change = None

    def _sample_now(self, *, after_step: bool = True) -> bool:
        """Take and store a snapshot; after a step, a non-finite signal means the run diverged.

        (Right after a reset a simulation may have nothing recorded yet: NaN signals are allowed there.)
        """
        assert self.sim is not None
        try:
            snapshot = self.sim.snapshot()
        except Exception as error:
            self._fail(f"drawing the state raised {type(error).__name__}: {error}")
            return False
        bad = [name for name, value in snapshot.signals.items() if not math.isfinite(value)]
        if bad and after_step:
            self._fail(f"signal {bad[0]} is not finite at t = {snapshot.t:.3f} s: the simulation diverged")
            return False
        self._sample(snapshot)
        return True

    def _sample(self, snapshot: Snapshot) -> None:
        self.history.append(snapshot.t, snapshot.signals)
        self.frame = snapshot
        self._last_sample = (snapshot.t, time.perf_counter())
        self.version += 1

    def _fail(self, reason: str) -> None:
        self.fault = reason
        self.paused = True
        self.version += 1

    def _finish(self) -> None:
        assert self.sim is not None and self.spec is not None and self.kit is not None
        self._sample_now()
        self.result = score(self.kit, self.sim, self.spec.variant, self.changed_params())
        if self.loop_at_end:
            self._reset_locked()
        else:
            self.finished = True
            self.version += 1

    # ----------------------------------------------------------------- commands (any thread)

    def pause(self) -> None:
        """Stop advancing sim time."""
        with self.lock:
            self.paused = True
            self.version += 1

    def resume(self) -> None:
        """Advance again (from a finished run: start it over). Refused while a fault is shown."""
        with self.lock:
            if self.fault:
                return
            if self.finished:
                self._reset_locked()
            self.paused = False
            self._anchor = None
            self.version += 1
        self._wake.set()

    def step_once(self) -> None:
        """Pause and advance exactly one control tick."""
        with self.lock:
            self.paused = True
            if self.sim is not None and not self.fault and not self.finished and self._tick():
                self._sample_now()
            self.version += 1

    def reset(self) -> None:
        """Back to t = 0 with the current parameter values; clears a fault."""
        with self.lock:
            self._reset_locked()
        self._wake.set()

    def _reset_locked(self) -> None:
        assert self.sim is not None
        try:
            self.sim.reset()
        except Exception as error:
            self._fail(f"reset raised {type(error).__name__}: {error}")
            return
        self.history.clear()
        self.authors.restart()
        self._restart_clock()
        self._sample_now(after_step=False)

    def _restart_clock(self) -> None:
        self.finished = False
        self.fault = ""
        self.drag_target = None
        self._hand = None
        self._drag_pending = None
        self._anchor = None
        self._last_sample = (-math.inf, -math.inf)
        self._pending_change = None
        self.epoch += 1
        self.version += 1

    def set_speed(self, speed: float | None) -> None:
        """Sim seconds per wall second; None = as fast as possible."""
        with self.lock:
            self.speed = speed
            self._anchor = None

    def set_param(self, name: str, value: Any, *, by: dict[str, Any] | None = None) -> Any:
        """Validate and queue a parameter change (applies at the next tick), asked for `by` whom; raises ParamError."""
        with self.lock:
            assert self.sim is not None
            count = len(self.sim.param_changes())
            stored = self.sim.set_param(name, value)
            self.authors.queued(name, by)
            running = not (self.paused or self.finished or self.fault)
            if running and self.sim.params.declaration(name).live:
                self._pending_change = (time.perf_counter(), count)
            self.version += 1
            return stored

    def request_drag(self, target_world_m: np.ndarray | None) -> None:
        """Pull the tip toward a point (None releases); applied at the next tick. Lock-free on purpose:
        it is called from the websocket event loop, which must never wait for a batch of ticks.

        The point comes from a client: one that is not three finite numbers is ignored, and one
        farther than `max_pull_m` from the tip is held on that sphere (a pointer off the screen
        must not fling the plant).
        """
        if target_world_m is None:
            self._drag_pending = (None,)
            self.drag_target = None
            return
        try:
            target = np.asarray(target_world_m, dtype=float)
        except (TypeError, ValueError):
            return
        if target.shape != (3,) or not np.all(np.abs(target) < 1e6):  # NaN, inf and 1e308 fail this
            return
        frame = self.frame
        tip = None if frame is None else frame.tip_world_m
        if tip is not None:
            offset = target - np.asarray(tip, dtype=float)
            distance = float(np.linalg.norm(offset))
            if distance > self._max_pull_m:
                target = np.asarray(tip, dtype=float) + offset * (self._max_pull_m / distance)
        self._drag_pending = (target,)

    # ----------------------------------------------------------------- reading

    def change_author(self, index: int) -> dict[str, Any] | None:
        """Who asked for the change at `index` of the run's parameter-change log (None: unknown or the server)."""
        with self.lock:
            if self.sim is not None:
                self.authors.sync(self.sim.param_changes())
            return self.authors.author(index)

    def status(self) -> RunStatus:
        """A consistent copy of the state shown by the panels."""
        with self.lock:
            sim = self.sim
            pull = None if self.frame is None else self.frame.drag_force_world_n
            return RunStatus(
                t=0.0 if sim is None else sim.t,
                duration_s=0.0 if sim is None else sim.duration_s,
                paused=self.paused,
                finished=self.finished,
                fault=self.fault,
                speed=self.speed,
                achieved_speed=self._achieved_speed,
                ticks=self._ticks,
                tick_cost_us=self._tick_cost_s * 1e6,
                lagging=self._lagging,
                last_latency_s=self._last_latency_s,
                alarms=() if self.frame is None else self.frame.alarms,
                drag_force_n=None if pull is None else float(np.linalg.norm(pull)),
            )


def _warm_up(sim: Simulation) -> None:
    """Step (`first_ticks`) and reset, before the run is shown and outside the lock.

    A kit's first tick may compile its kernels (seconds on a cold cache); done here, it never
    holds the runtime's lock. A first tick that fails is left for the run's own first tick to
    report as a fault.
    """
    with contextlib.suppress(Exception):  # reported by the run's own first tick, with the console up
        first_ticks(sim)
    note = cold_cache_note()
    if note:
        print(note, file=sys.stderr, flush=True)
    sim.reset()
