"""One run of the Zylon arm: random-step reference, full-state feedback, plant and Lyapunov monitor.

Each 10 ms tick: pick q* from the schedule, update N_x(q*) and the law when anything changed,
integrate the closed loop in `plant_substeps` steps, evaluate V and record one row. A "V segment"
is a stretch with fixed target and gains, over which V must not increase; each new target or
gain change starts one (V jumps there by construction).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from cdm_console.control.zylon.full_state import FullStateController
from cdm_console.control.zylon.gains import GAIN_RTOL, FullStateGains, GainCheck, check_gains, gains_46
from cdm_console.control.zylon.lyapunov import LyapunovMonitor
from cdm_console.control.zylon.random_steps import StepSchedule, interval_lengths, random_steps
from cdm_console.model.zylon.arm import RigidArm, gravity_lipschitz_bound
from cdm_console.model.zylon.cable import CablePairs, draw_cables
from cdm_console.model.zylon.description import CableParams, ZylonDescription
from cdm_console.model.zylon.sensors import FullStateSensors
from cdm_console.model.zylon.urdf import joint_names
from cdm_console.params import ParamSet
from cdm_console.sim.param_changes import ParamChanges
from cdm_console.sim.recorder import Recorder
from cdm_console.sim.simulation import GaugeView, Health, PlotSpec, Snapshot
from cdm_console.sim.zylon.integrator import ClosedLoopIntegrator, PlantState
from cdm_console.sim.zylon.metrics import step_metrics
from cdm_console.sim.zylon.parameters import TICK_S
from cdm_console.sim.zylon.views import cable_views

#: A run whose joint error exceeds this (rad) has diverged and stops.
DIVERGED_RAD = math.pi


class ZylonSimulation:
    """Implements `cdm_console.sim.simulation.Simulation` for the Zylon arm."""

    robot = "zylon_6dof"
    controller_name = "full_state"
    experiment_name = "random_steps"
    control_dt = TICK_S

    def __init__(self, desc: ZylonDescription, params: ParamSet, calibration: str = "none") -> None:
        self.desc = desc
        self.params = params
        self.changes = ParamChanges(params)
        self.calibration = calibration
        self.arm = RigidArm(desc.arm)
        self.n = desc.arm.n
        self.alpha = gravity_lipschitz_bound(desc.arm)
        self.nominal = CablePairs.build(desc.arm, [desc.cable] * self.n)
        self._names = joint_names(self.n)
        self._columns = self._column_names()
        self.reset()

    # --- configuration -------------------------------------------------------------------------

    def _column_names(self) -> tuple[str, ...]:
        return tuple(self._column_units())

    def _column_units(self) -> dict[str, str]:
        """Every recorded column with its unit."""
        units = {"t": "s", "status.interval": "-", "status.v_segment": "-", "status.V": "J", "status.V1": "J",
                 "status.V2": "J", "status.V3": "J", "status.V4": "J"}
        per_joint = {"reference.q_star": "rad", "measurement.q": "rad", "measurement.qdot": "rad/s",
                     "measurement.sigma1": "-", "measurement.sigma2": "-", "command.u": "m/s", "truth.delta_f": "N"}
        for base, unit in per_joint.items():
            units.update({f"{base}_{j + 1}": unit for j in range(self.n)})
        return units

    def _vector(self, prefix: str) -> np.ndarray:
        return np.array([self.params[f"{prefix}_{j + 1}"] for j in range(self.n)], dtype=float)

    def _gains(self) -> FullStateGains:
        """K_p from the parameters: (46) from K_p3, K_p4, or as given in expert mode."""
        kp3, kp4 = self._vector("kp3"), self._vector("kp4")
        if not self.params["expert_gains"]:
            return gains_46(self.nominal, kp3, kp4)
        return FullStateGains(kp1=self._vector("kp1"), kp2=self._vector("kp2"), kp3=kp3, kp4=kp4)

    def _schedule(self) -> StepSchedule:
        p = self.params
        lengths = interval_lengths(p.si("hold_s"), p.si("step_interval_s"), p.si("last_interval_s"), p["steps"])
        return random_steps(self.n, p["seed"], lengths, p.si("step_amplitude"), self.desc.arm.joint_limit_rad)

    def _true_cables(self) -> list[CableParams]:
        if not self.params["cable_draw"]:
            return [self.desc.cable] * self.n
        rng = np.random.default_rng(self.params["cable_seed"])
        return draw_cables(self.desc.cable, self.desc.cable_uncertainty, self.n, rng)

    def _configure(self) -> None:
        """Rebuild everything derived from the parameters; the plant state is kept."""
        self.schedule = self._schedule()
        self.duration_s = self.schedule.duration_s
        self.true_cables = self._true_cables()
        self.plant = CablePairs.build(self.desc.arm, self.true_cables)
        self.gains = self._gains()
        self.check: GainCheck = check_gains(self.nominal, self.gains, self.alpha)
        self._all_satisfy_46 = self._all_satisfy_46 and self.check.satisfies_46
        self.controller = FullStateController(self.arm, self.nominal, self.gains)
        p = self.params
        self.integrator = ClosedLoopIntegrator(self.arm, self.plant, TICK_S / p["plant_substeps"])
        if p["sensing"] == "sampled":
            self.integrator.sensors = FullStateSensors(self.n, p["joint_encoder_bits"], p["tension_resolution_n"],
                                                       self.nominal.k1_n, self.integrator.dt_s)
        self._interval = -1

    # --- Simulation protocol -------------------------------------------------------------------

    def reset(self) -> None:
        """Back to t = 0: the initial configuration at its static equilibrium, V = 0."""
        self.health = Health()
        self.changes.restart()
        self._drag_target: np.ndarray | None = None
        self._all_satisfy_46 = True
        self._configure()
        q0 = self.schedule.targets_rad[0].copy()
        sigma1, sigma2 = self.plant.static_strains(self.arm.gravity(q0))
        self.x = PlantState(sigma1, sigma2, q0, np.zeros(self.n))
        self.tick = 0
        self.t = 0.0
        self.v_start: list[float] = []
        self._segment_max_rise = -math.inf
        self.recording = Recorder(self._columns, int(self.duration_s / TICK_S) + 2)
        self._update_target()
        self._record()

    def _update_target(self) -> None:
        """Apply the target of the current tick when it changed; start a new V segment."""
        k = self.schedule.interval_at(self.t + 1e-9)
        if k == self._interval:
            return
        self._interval = k
        self.target = self.controller.target(self.schedule.targets_rad[k])
        self.law = self.controller.law(self.target)
        self.integrator.set_law(self.law)
        self.monitor = LyapunovMonitor(self.arm, self.nominal, self.gains.kp4, self.target)
        self.lyapunov = self.monitor.parts(self.x.sigma1, self.x.q, self.x.v)
        self.v_start.append(self.lyapunov.total)
        self._segment_max_rise = -math.inf

    def step(self) -> None:
        """Advance one tick (10 ms)."""
        if not self.health.ok:
            return
        if self.changes.apply(self.t):
            self._configure()
        self._update_target()
        self._apply_drag()
        self.integrator.advance(self.x, self.params["plant_substeps"])
        self.tick += 1
        self.t = self.tick * TICK_S
        previous = self.lyapunov.total
        self.lyapunov = self.monitor.parts(self.x.sigma1, self.x.q, self.x.v)
        self._check_lyapunov(previous)
        self._check_health()
        self._record()

    def _check_lyapunov(self, previous: float) -> None:
        """Track V's largest rise in this segment; log the first tick it exceeds the tolerance."""
        start = self.v_start[-1]
        if start <= 0:
            return
        rise = (self.lyapunov.total - previous) / start
        tolerance = self.params["v_tolerance"]
        if rise > tolerance >= self._segment_max_rise:
            self.health.events.append(f"t = {self.t:.2f} s: V rose by {rise:.3g} of V at the step (tolerance "
                                      f"{tolerance:.3g}){'' if self.check.satisfies_46 else '; gains violate (46)'}")
        self._segment_max_rise = max(self._segment_max_rise, rise)

    def _apply_drag(self) -> None:
        if self._drag_target is None:
            self.integrator.external_torque_nm[:] = 0.0
            return
        tip = self.arm.chain_points(self.x.q)[-1]
        force = self.params["drag_stiffness"] * (self._drag_target - tip)
        self.integrator.external_torque_nm[:] = self.arm.tip_jacobian(self.x.q).T @ force

    def _check_health(self) -> None:
        error = self.target.q - self.x.q
        if not (np.isfinite(self.x.q).all() and np.isfinite(self.x.sigma1).all()):
            self._diverged("state is not finite")
        elif np.abs(error).max() > DIVERGED_RAD:
            self._diverged(f"joint error {np.max(np.abs(error)):.3g} rad exceeds {DIVERGED_RAD:.3g} rad")

    def _diverged(self, reason: str) -> None:
        self.health.ok = False
        self.health.reason = f"diverged at t = {self.t:.2f} s: {reason}"
        self.health.events.append(self.health.reason)

    def _record(self) -> None:
        """One row: the measurement the law acted on last (continuous sensing: the exact state) and its u."""
        x, lyap, n = self.x, self.lyapunov, self.n
        y = self.integrator.last_measurement
        if y is None:
            y = np.concatenate((x.sigma1, x.sigma2, x.q, x.v))
            u = self.law.command(x.sigma1, x.sigma2, x.q, x.v)
        else:
            u = self.integrator.last_command
        head = [self.t, self._interval, len(self.v_start) - 1, lyap.total, lyap.v1, lyap.v2, lyap.v3, lyap.v4]
        row = np.concatenate((head, self.target.q, y[2 * n: 3 * n], y[3 * n:], y[:n], y[n: 2 * n], u,
                              self.plant.net_force_n(x.sigma1)))
        self.recording.append(row)

    def set_param(self, name: str, value: Any) -> Any:
        """Validate and queue a change; it applies at the next tick."""
        return self.changes.request(name, value)

    def drag(self, target_world_m: np.ndarray | None) -> None:
        """Pull the tip toward `target_world_m` through the drag spring (None releases it)."""
        self._drag_target = None if target_world_m is None else np.asarray(target_world_m, dtype=float).copy()

    def record(self, start: int = 0) -> dict[str, np.ndarray]:
        """Recorded rows from `start` on (see `_column_names`)."""
        return self.recording.rows(start)

    def param_changes(self) -> list[tuple[float, str, Any]]:
        """Every applied parameter change as (sim time, name, value)."""
        return self.changes.log()

    def metadata(self) -> dict[str, Any]:
        """Robot, controller, experiment, calibration, seeds, the true cables and the gain checks."""
        return {
            "robot": self.robot,
            "controller": self.controller_name,
            "experiment": self.experiment_name,
            "calibration": self.calibration,
            "seed": self.params["seed"],
            "params": self.params.as_dict(),
            "true_cables": [
                {"k1_n": c.k1_n, "c2_ns": c.c2_ns, "k3_n": c.k3_n, "c3_ns": c.c3_ns} for c in self.true_cables
            ],
            "gains_satisfy_46": self.check.satisfies_46,
            "condition_25": {"lambda_min_g2": self.check.lambda_min_g2, "alpha": self.alpha,
                             "holds": self.check.satisfies_25},
            "gain_violations": list(self.check.violations),
            "gains_satisfy_46_for_true_cables": check_gains(self.plant, self.gains, self.alpha).satisfies_46,
            "column_units": self._column_units(),
        }

    def metrics(self) -> dict[str, Any]:
        """The five metrics of the random-steps experiment (see `metrics.step_metrics`)."""
        return step_metrics(
            self.recording.views(),  # views, not copies: a 450 s run's columns are 20 MB
            self.n,
            self.v_start,
            settling_fraction=self.params["settling_fraction"],
            settling_floor_rad=self.params.si("settling_floor"),
            gains_satisfy_46=self._all_satisfy_46,
        )

    # --- console -------------------------------------------------------------------------------

    def plot_specs(self) -> tuple[PlotSpec, ...]:
        """q_e, σ_e1 and V, live."""
        labels = tuple(f"J{j + 1}" for j in range(self.n))
        return (
            PlotSpec("Joint error q_e", tuple(f"q_e_{j + 1}" for j in range(self.n)), "rad", labels),
            PlotSpec("Cable strain error σ_e1", tuple(f"sigma_e1_{j + 1}" for j in range(self.n)), "-", labels),
            PlotSpec("Lyapunov function V (eq. 20)", ("V",), "J", ("V",)),
        )

    def snapshot(self) -> Snapshot:
        """Pose, cables coloured by tension, the target as signals, and the alarms."""
        x, target = self.x, self.target
        signals: dict[str, float] = {"V": self.lyapunov.total, "gains_satisfy_46": float(self.check.satisfies_46),
                                     "condition_25": float(self.check.satisfies_25),
                                     "lambda_min_g2": self.check.lambda_min_g2, "alpha": self.alpha}
        for j in range(self.n):
            signals[f"q_e_{j + 1}"] = float(target.q[j] - x.q[j])
            signals[f"sigma_e1_{j + 1}"] = float(target.sigma1[j] - x.sigma1[j])
            signals[f"q_star_{j + 1}"] = float(target.q[j])
        net_force = self.plant.net_force_n(x.sigma1)
        return Snapshot(
            t=self.t,
            joint_angles_rad=dict(zip(self._names, (float(v) for v in x.q), strict=True)),
            cables=cable_views(self.arm, x.q, net_force, self.desc.pretension_n),
            signals=signals,
            tip_world_m=self.arm.chain_points(x.q)[-1],
            alarms=self._alarms(net_force),
            gauges=self._gauges(),
            ghost_joint_angles_rad=dict(zip(self._names, (float(v) for v in target.q), strict=True)),
        )

    def _gauges(self) -> tuple[GaugeView, ...]:
        """(25) as λ_min(G₂) against α, (46) as the largest gain deviation, and the V check."""
        required = gains_46(self.nominal, self.gains.kp3, self.gains.kp4)
        deviation = max(np.max(np.abs(self.gains.kp1 - required.kp1)), np.max(np.abs(self.gains.kp2 - required.kp2)))
        lam, alpha = self.check.lambda_min_g2, self.alpha
        rise = max(self._segment_max_rise, -1.0)
        return (
            GaugeView("(25) λ_min(G₂) > α", lam, alpha, max(2.0 * lam, 2.0 * alpha), "N·m/rad"),
            GaugeView("(46) K_p1,2 off the gain rule, largest", float(deviation), 0.0,
                      GAIN_RTOL * float(np.max(np.abs(required.kp1))), "m/s"),
            GaugeView("V rise since the step / V(step)", rise, -1.0, self.params["v_tolerance"], ""),
        )

    def _alarms(self, net_force: np.ndarray) -> tuple[str, ...]:
        alarms = list(self.check.violations)
        if self._segment_max_rise > self.params["v_tolerance"]:
            alarms.append(f"V increased by {self._segment_max_rise:.3g} of its value at the step "
                          f"(tolerance {self.params['v_tolerance']:.3g})")
        limit = self.desc.arm.joint_limit_rad
        beyond = np.flatnonzero(np.abs(self.x.q) > limit)
        alarms += [f"joint {j + 1} beyond ±{math.degrees(limit):.0f}°" for j in beyond]
        slack = np.flatnonzero(0.5 * np.abs(net_force) > self.desc.pretension_n)
        alarms += [f"joint {j + 1}: a cable half would be slack" for j in slack]
        if not self.health.ok:
            alarms.append(self.health.reason)
        return tuple(alarms)
