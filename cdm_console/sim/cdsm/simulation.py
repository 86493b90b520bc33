"""One charging run of the 3-DOF CDSM: sensors, high level, tension distribution, low level, plant.

Per control tick (4 ms, Sec. 6.1): quantised joint encoders, load cells and motor encoders are
read; the high-level law gives mu; the distribution (eq. 17) with the controller's nominal J_hat
gives the desired input tensions; the tension loop (Theorem 3) gives the motor torques; the plant
integrates the tick. The controller sees only measurements and nominal knowledge; the plant's
attachment points carry a seeded error and its cables are elastic.
"""

from __future__ import annotations

import copy
import math
from dataclasses import replace
from typing import Any

import numpy as np

from cdm_console.control.cdsm.distribution import TensionDistributor
from cdm_console.control.cdsm.high_level import AdaptiveRobust, Pid, Reference
from cdm_console.control.cdsm.params import declared
from cdm_console.control.cdsm.tension_control import TensionController
from cdm_console.control.cdsm.trajectory import ChargingPath, JointReference
from cdm_console.model.cdsm.description import CdsmDescription, load_description, perturbed
from cdm_console.model.cdsm.regressor import regressor
from cdm_console.model.cdsm.urdf import JOINT_NAMES
from cdm_console.params import ParamSet
from cdm_console.sim.batched import SteppedInBatches
from cdm_console.sim.cdsm.metrics import charging_metrics, gain_conditions
from cdm_console.sim.cdsm.plant import CdsmPlant
from cdm_console.sim.param_changes import ParamChanges
from cdm_console.sim.recorder import Recorder
from cdm_console.sim.simulation import CableView, GaugeView, Health, PathView, PlotSpec, Snapshot

_J, _C = (1, 2, 3), range(1, 7)
COLUMN_UNITS: dict[str, str] = {
    "t": "s",
    **{f"reference.q{j}": "rad" for j in _J}, **{f"measurement.q{j}": "rad" for j in _J},
    **{f"truth.q{j}": "rad" for j in _J}, **{f"command.mu{j}": "N·m" for j in _J},
    **{f"command.tension_d{i}": "N" for i in _C}, **{f"measurement.tension{i}": "N" for i in _C},
    **{f"truth.tension{i}": "N" for i in _C}, **{f"command.motor_torque{i}": "N·m" for i in _C},
    **{f"truth.friction_err{i}": "N" for i in _C},
    "reference.tip_x": "m", "reference.tip_y": "m", "truth.tip_x": "m", "truth.tip_y": "m", "truth.tip_phi": "rad",
    "truth.path_error_m": "m", "truth.segment_tension_min": "N", "truth.segment_tension_max": "N",
    "truth.param_err_norm": "-", "truth.eta_norm": "N·m", "status.sigma_norm": "rad/s", "status.varsigma_hat": "N·m",
    "status.feasible": "-",
}
COLUMNS = tuple(COLUMN_UNITS)
"""Recorded columns in row order with their units. A row at time t holds the reference and the plant
at t, and the measurements and commands of the tick that ended at t. tip_y is the world's z,
truth.friction_err is (tau_f - tau_f_hat)/D per cable, truth.eta_norm is |eta| of eq. (31)."""


def _world(planar: np.ndarray) -> np.ndarray:
    """Planar model points (x, y) as world points (x, 0, y): the arm moves in the world's x-z plane."""
    planar = np.asarray(planar, dtype=float)
    return np.stack([planar[..., 0], np.zeros(planar.shape[:-1]), planar[..., 1]], axis=-1)


class CdsmSimulation(SteppedInBatches):
    """The `Simulation` of a charging run with controller theorem1, theorem2 or pid."""

    robot = "cdsm_3dof"
    experiment_name = "charging"

    def __init__(self, controller: str, overrides: dict[str, Any] | None = None,
                 desc: CdsmDescription | None = None) -> None:
        self.desc = desc or load_description()
        self.controller_name = controller
        self.params = ParamSet.of(declared(self.desc, controller), overrides)
        self.control_dt = self.desc.control_period_s
        self.changes = ParamChanges(self.params)
        self.reset()

    def reset(self) -> None:
        """Back to t = 0 with the current parameters: new plant, controllers and recording."""
        self.changes.restart()
        p, desc = self.params, self.desc
        self.t = 0.0
        self.health = Health()
        path = desc.path
        self.path = ChargingPath(
            centre_m=(path["centre_x"], path["centre_y"]), radius_m=path["radius"],
            central_angle_rad=path["central_angle"], phi0_rad=path["phi0"], phi1_rad=path["phi1"],
            arc_duration_s=p.si("arc_duration"), line_length_m=p.si("line_length"),
            line_duration_s=p.si("line_duration"))
        self.duration_s = self.path.duration_s
        samples = np.linspace(0.0, self.duration_s, 240)
        self._planned_path = _world(np.array([self.path.pose(t)[0][:2] for t in samples]))
        # the path is fixed for a run (its parameters apply at reset), so sample it once per tick
        reference = JointReference(self.path, desc.arm)
        ticks = np.arange(round(self.duration_s / self.control_dt) + 2) * self.control_dt
        self._ref_table = [Reference(*row) for row in zip(*reference.table(ticks), strict=True)]
        self._ref_tips = [desc.arm.tip_pose(ref.q) for ref in self._ref_table]
        self._ref_arrays: tuple[np.ndarray, ...] | None = None
        model = replace(desc.routing, mu=p["capstan_mu"])
        true_routing = perturbed(model, p.si("routing_error"), p["routing_error_seed"])
        self.nominal_routing = replace(model, paid_out=p["capstan_model"] == "paid_out")
        self.plant = CdsmPlant(desc, true_routing, p["joint_friction"], cable_stiffness=p.si("cable_stiffness"),
                               plant_step_s=p.si("plant_step"))
        self.pi_true = self.plant.pi
        self.distributor = TensionDistributor()
        q0 = self._ref_table[0].q + p.si("initial_error")
        self.high = self._high_level(q0)
        self.low = TensionController(desc.actuator, {k: p[k] for k in ("Lambda1", "K_s", "K_r")})
        # The tension loop runs before t = 0: the cables already carry the first desired tensions,
        # so the RISE term starts from e(0) = 0 (eq. 59) and the arm starts at rest at q(0).
        first, _, _ = self._desired_tensions(copy.deepcopy(self.high), q0, np.zeros(3), self._ref_table[0])
        self.plant.reset(q0, first.tensions)
        self._joint_quantum = 2 * math.pi / 2 ** desc.sensors["joint_encoder_bits"]
        self._motor_quantum = 2 * math.pi / 2 ** desc.sensors["motor_encoder_bits"]
        self._tension_quantum = desc.sensors["tension_resolution"]
        self._q_prev = self._read_joints()
        self._x_prev = self._read_sliders()
        self.recorder = Recorder(COLUMNS, len(ticks))

    def _high_level(self, q0: np.ndarray) -> AdaptiveRobust | Pid:
        p = self.params
        gains = {name: p[name] for name in p.declarations}
        # the controller knows the nominal pi (Table 2 and the file's F), never the plant's
        nominal = self.desc.paper_pi(self.desc.joint_friction)
        if self.controller_name == "pid":
            # Like the theorems, which start from the paper's pi_hat(0) and vs_hat(0), the PID starts
            # by default from its own initial state, an empty integral: the model-free baseline has
            # no g, so the arm first sags until the integral holds it. 'holding' preloads the
            # nominal g(q(0)), as a PID that held the arm at q(0) before the run would have.
            if p["pid_start"] == "empty":
                return Pid(gains)
            zero = np.zeros(3)
            hold = regressor(np.array(self.desc.arm.lengths_m), q0, zero, zero, zero) @ nominal
            ki = np.array([gains[f"Ki_{j}"] for j in (1, 2, 3)])
            return Pid(gains, integral=np.divide(hold, ki, out=np.zeros(3), where=ki > 0))
        pi0 = p["pi_hat0_scale"] * nominal
        if self.controller_name == "theorem1":
            return AdaptiveRobust(1, self.desc.arm.lengths_m, gains, pi0, np.full(13, -np.inf), np.full(13, np.inf))
        span = p["pi_proj_range"] * np.abs(nominal)
        return AdaptiveRobust(2, self.desc.arm.lengths_m, gains, pi0, nominal - span, nominal + span,
                              varsigma_hat=p["varsigma0"])

    def _desired_tensions(self, high: AdaptiveRobust | Pid, q_m: np.ndarray, qd_m: np.ndarray, ref: Reference):
        """High level, then the distribution with the nominal J_hat: (distribution, mu, nominal cables)."""
        mu = high.step(q_m, qd_m, ref, self.control_dt)
        nominal = self.nominal_routing.evaluate(q_m, qd_m, self.desc.arm.lengths_m)
        p = self.params
        return self.distributor.solve(nominal.jacobian, mu, p["T_min"], p["T_max"]), mu, nominal

    def _reference(self, t: float) -> Reference:
        return self._ref_table[self._tick_of(t)]

    def _tick_of(self, t: float) -> int:
        return min(round(t / self.control_dt), len(self._ref_table) - 1)

    def step(self) -> None:
        """One control tick; stops (health.ok = False) if the plant diverges."""
        if not self.health.ok:
            return
        self._follow(self.changes.apply(self.t))
        dt = self.control_dt
        q_m = self._read_joints()
        qd_m = (q_m - self._q_prev) / dt
        self._q_prev = q_m
        x_m = self._read_sliders()
        xd_m = (x_m - self._x_prev) / dt
        self._x_prev = x_m
        tension_m = np.round(self.plant.tension / self._tension_quantum) * self._tension_quantum
        ref = self._reference(self.t)
        dist, mu, nominal = self._desired_tensions(self.high, q_m, qd_m, ref)
        slider_acc_ff = -nominal.cable_gradients @ ref.qdd
        torque = self.low.step(dist.tensions, tension_m, xd_m, slider_acc_ff, dt)
        truth_j = self.plant.cables.jacobian
        xd_before = self.plant.state.xd.copy()
        self.plant.advance(torque, dt)
        self.t += dt
        s = self.plant.state
        act = self.desc.actuator
        friction_err = (act.reflected_mass_kg * ((s.xd - xd_before) / dt - slider_acc_ff)
                        + act.slider_damping * (xd_before - xd_m))
        eta = mu - truth_j @ dist.tensions
        self._record(mu, dist.tensions, tension_m, torque, friction_err, float(np.linalg.norm(eta)),
                     q_m, dist.feasible)
        self._check_health()

    def _run_compiled(self, n: int) -> bool:
        """Up to n ticks in the compiled tick (`sim.cdsm.compiled_run`); False where the run cannot take it."""
        from cdm_console.sim.cdsm import compiled_run  # imports this module

        return compiled_run.run(self, n)

    def reference_arrays(self) -> tuple[np.ndarray, ...]:
        """(q_d, q_d_dot, q_d_ddot, reference tip) of every tick, as (ticks, 3) arrays for the compiled tick."""
        if self._ref_arrays is None:
            table = self._ref_table
            self._ref_arrays = (np.array([r.q for r in table]), np.array([r.qd for r in table]),
                                np.array([r.qdd for r in table]), np.array(self._ref_tips))
        return self._ref_arrays

    def _check_health(self) -> None:
        """Stop with the reason when the state is not finite, a joint runs away or a cable tension does."""
        s, tension = self.plant.state, self.plant.tension
        limit = self.desc.tension_runaway_factor * self.params["T_max"]
        reason = ""
        speed = np.abs(s.v).max()
        if not (np.isfinite(s.q).all() and np.isfinite(speed) and np.isfinite(tension).all()):
            reason = "state is not finite"
        elif speed >= 100.0:
            reason = f"joint speed {speed:.0f} rad/s"
        elif tension.max() > limit:
            reason = (f"cable{int(np.argmax(tension)) + 1} tension {tension.max():.0f} N above "
                      f"{self.desc.tension_runaway_factor:g} x T_max = {limit:.0f} N")
        if reason:
            self.health.ok = False
            self.health.reason = f"diverged at t = {self.t:.3f} s: {reason}"
            self.health.events.append(self.health.reason)

    def _read_joints(self) -> np.ndarray:
        return np.round(self.plant.state.q / self._joint_quantum) * self._joint_quantum

    def _read_sliders(self) -> np.ndarray:
        lead = self.desc.actuator.lead_m_per_rad
        return np.round(self.plant.state.x / lead / self._motor_quantum) * self._motor_quantum * lead

    def _record(self, mu, tensions_d, tension_m, torque, friction_err, eta_norm, q_m, feasible) -> None:
        s, cables, tension = self.plant.state, self.plant.cables, self.plant.tension
        tick = self._tick_of(self.t)
        q_d, ref_tip = self._ref_table[tick].q, self._ref_tips[tick]
        tip = self.desc.arm.tip_pose(s.q)
        segments = np.repeat(tension, 5) * cables.ratios
        high = self.high
        adaptive = isinstance(high, AdaptiveRobust)
        pi_err = float(np.linalg.norm(high.pi_hat - self.pi_true)) if adaptive else math.nan
        vs = high.varsigma_hat if adaptive and high.theorem == 2 else math.nan
        self.recorder.append(np.concatenate([
            [self.t], q_d, q_m, s.q, mu, tensions_d, tension_m, tension, torque, friction_err,
            [ref_tip[0], ref_tip[1], tip[0], tip[1], tip[2], self.path.distance_m(tip[:2]),
             min(segments.min(), tension.min()), max(segments.max(), tension.max()),
             pi_err, eta_norm, float(np.linalg.norm(high.sigma)), vs, float(feasible)],
        ]))

    def set_param(self, name: str, value: Any) -> Any:
        """Validate now, apply at the next tick (parameters marked live=False take effect on reset)."""
        return self.changes.request(name, value)

    def _follow(self, applied: list[tuple[str, Any]]) -> None:
        """Hand applied gains to the controllers that use them (the rest apply at the next reset)."""
        for name, value in applied:
            if name in self.high.gains:
                self.high.gains[name] = value
            if name in self.low.gains:
                self.low.gains[name] = value

    def param_changes(self) -> list[tuple[float, str, Any]]:
        return self.changes.log()

    def snapshot(self) -> Snapshot:
        """The arm, its six routed cables coloured by input tension, the reference pose as a ghost."""
        s, cables = self.plant.state, self.plant.cables
        pts = cables.points_world_m.reshape(6, 6, 2)
        t_min, t_max = self.params["T_min"], self.params["T_max"]
        views = tuple(
            CableView(name=f"cable{i + 1}", points_world_m=_world(pts[i]),
                      tension_n=float(self.plant.tension[i]), low_limit_n=t_min, high_limit_n=t_max)
            for i in range(6)
        )
        tip = self.desc.arm.tip_pose(s.q)
        ref = self._reference(self.t)
        alarms = self._tension_alarms(t_min, t_max)
        segment_min = float((np.repeat(self.plant.tension, 5) * cables.ratios).min())
        gauges = [GaugeView("min segment tension", segment_min, 0.0, t_max, "N")]
        if self.controller_name == "theorem2":  # (24) with 1/2 < alpha <= 1 holds for any K_D > 0
            gauges.append(GaugeView("(24) alpha = Lambda", self.params["Lambda"], 0.5, 1.0))
        return Snapshot(
            t=self.t, joint_angles_rad={n: float(v) for n, v in zip(JOINT_NAMES, s.q, strict=True)},
            cables=views, signals=self._signals(), tip_world_m=_world(tip[:2]), alarms=alarms,
            gauges=tuple(gauges), paths=self._paths(),
            ghost_joint_angles_rad={n: float(v) for n, v in zip(JOINT_NAMES, ref.q, strict=True)})

    def _tension_alarms(self, t_min: float, t_max: float) -> tuple[str, ...]:
        """Slack cables, and cables outside the safe envelope [T_min - margin, T_max + margin]."""
        margin, alarms = self.desc.tension_alarm_margin, []
        for i, tension in enumerate(self.plant.tension):
            if tension <= 0.0:
                alarms.append(f"cable{i + 1} slack")
            elif not t_min - margin <= tension <= t_max + margin:
                alarms.append(f"cable{i + 1} tension {tension:.0f} N outside [T_min, T_max] = "
                              f"[{t_min:g}, {t_max:g}] N by more than {margin:g} N")
        if not self.health.ok:
            alarms.append(self.health.reason)
        return tuple(alarms)

    def _paths(self) -> tuple[PathView, ...]:
        """The planned end-effector path (the whole run) and the path the plug actually took so far."""
        rec = self.recorder
        stride = max(1, rec.length // 400)  # at most ~400 points: the console re-sends a path as it grows
        actual = _world(np.stack([rec.column("truth.tip_x")[::stride], rec.column("truth.tip_y")[::stride]], axis=-1))
        return (PathView("planned path", self._planned_path, (40, 160, 60)),
                PathView("actual path", actual, (230, 80, 30)))

    def _signals(self) -> dict[str, float]:
        rec = self.recorder
        if rec.length == 0:
            return {}
        last = {name: rec.last(name) for name in rec.columns}
        out = {f"q_err{j}_deg": math.degrees(last[f"reference.q{j}"] - last[f"truth.q{j}"]) for j in (1, 2, 3)}
        out.update({f"tension{i}_n": last[f"truth.tension{i}"] for i in range(1, 7)})
        out.update({f"tension_d{i}_n": last[f"command.tension_d{i}"] for i in range(1, 7)})
        out.update({"T_min_n": self.params["T_min"], "T_max_n": self.params["T_max"],
                    "path_err_mm": 1e3 * last["truth.path_error_m"]})
        if self.controller_name != "pid":  # only signals this controller has (the console wants finite ones)
            out["param_err_norm"] = last["truth.param_err_norm"]
        if self.controller_name == "theorem2":
            out["varsigma_hat"] = last["status.varsigma_hat"]
        return out

    def plot_specs(self) -> tuple[PlotSpec, ...]:
        specs = [
            PlotSpec("joint errors q̃ = q − q_d", ("q_err1_deg", "q_err2_deg", "q_err3_deg"), "deg",
                     ("q̃₁", "q̃₂", "q̃₃")),
            PlotSpec("input tensions", (*(f"tension{i}_n" for i in range(1, 7)), "T_min_n", "T_max_n"), "N",
                     (*(f"T{i}" for i in range(1, 7)), "T_min", "T_max"), dashed=("T_min_n", "T_max_n")),
            PlotSpec("end-effector path error", ("path_err_mm",), "mm", ("path error",)),
        ]
        if self.controller_name != "pid":
            specs.append(PlotSpec("parameter error ‖π̃‖", ("param_err_norm",), "-", ("‖π̃‖",)))
        if self.controller_name == "theorem2":
            specs.append(PlotSpec("uncertainty bound estimate ς̂", ("varsigma_hat",), "N·m", ("ς̂",)))
        return tuple(specs)

    def drag(self, target_world_m: np.ndarray | None) -> None:
        """Pull the plug tip toward the target through a 200 N/m spring (None releases it)."""
        if target_world_m is None:
            self.plant.external_torque = np.zeros(3)
            return
        s = self.plant.state
        tip = self.desc.arm.tip_pose(s.q)
        force = 200.0 * (np.asarray(target_world_m)[[0, 2]] - tip[:2])
        self.plant.external_torque = self.desc.arm.tip_jacobian(s.q)[:2].T @ force

    def record(self, start: int = 0) -> dict[str, np.ndarray]:
        return self.recorder.rows(start)

    def metadata(self) -> dict[str, Any]:
        """Robot, controller, experiment, seed, every parameter and the sufficient gain conditions."""
        return {"robot": self.robot, "controller": self.controller_name, "experiment": self.experiment_name,
                "calibration": "none", "seed": self.params["routing_error_seed"], "params": self.params.as_dict(),
                "column_units": dict(COLUMN_UNITS), "gain_conditions": gain_conditions(self)}

    def metrics(self) -> dict[str, Any]:
        return charging_metrics(self.recorder, self.path.arc_duration_s)
