"""One run of the planar arm: reference -> encoders -> controller -> drives -> cable pairs -> arm, per tick."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from cdm_console.api import (
    CableView,
    GaugeView,
    Health,
    ParamChanges,
    ParamSet,
    PlotSpec,
    Recorder,
    Snapshot,
)
from cdm_planar_arm.controller import ArmMeasurement, GravityPdController
from cdm_planar_arm.description import PlanarArmDescription
from cdm_planar_arm.dynamics import ArmDynamics, build_model
from cdm_planar_arm.plant import ArmPlant, PlantState

COLUMNS = ("t", "reference.theta1", "reference.theta2", "measurement.theta1", "measurement.theta2",
           "measurement.q1", "measurement.q2", "command.tau1", "command.tau2", "command.q_d1", "command.q_d2",
           "truth.T1_plus", "truth.T1_minus", "truth.T2_plus", "truth.T2_minus")
COLUMN_UNITS = {c: ("s" if c == "t" else "N" if c.startswith("truth.T") else "N·m" if ".tau" in c else "rad")
                for c in COLUMNS}
ANGLE_LIMIT_RAD = math.radians(170.0)


def cosine_move(start: np.ndarray, target: np.ndarray, move_time: float, t: float) -> tuple[np.ndarray, np.ndarray]:
    """theta_d and theta_d' of a cosine move from `start` to `target` in `move_time`, then a hold (rad, rad/s)."""
    if t >= move_time:
        return target.copy(), np.zeros(2)
    phase = math.pi * t / move_time
    return (start + 0.5 * (target - start) * (1.0 - math.cos(phase)),
            0.5 * (target - start) * math.pi / move_time * math.sin(phase))


class PlanarArmSimulation:
    """Implements the console's `Simulation` protocol."""

    robot = "planar_arm"

    def __init__(self, d: PlanarArmDescription, experiment: str, params: ParamSet) -> None:
        self.d, self.experiment_name, self.params = d, experiment, params
        self.controller_name = GravityPdController.name
        self.control_dt = d.control_dt
        self.duration_s = float(d.experiments[experiment]["duration_s"])
        self.changes = ParamChanges(params)
        self.reset()

    # -- Simulation protocol ------------------------------------------------------------------

    def reset(self) -> None:
        """t = 0, the arm held still at the start pose by the cables (true static equilibrium)."""
        self.changes.restart()
        self.t = 0.0
        self.health = Health()
        self._target: np.ndarray | None = None
        self.truth_dynamics = ArmDynamics(build_model(self.d, self.params["load_kg"]), self.d.tip_frame)
        theta0, _ = self._reference(0.0)
        k = self.params.si("k_true")
        hold = self.truth_dynamics.gravity(theta0)
        r_j, r_m = self.d.pulley_radius_m, self.d.drum_radius_m
        q0 = (r_j * theta0 + hold / (2.0 * k * r_j)) / r_m
        state = PlantState(theta0, np.zeros(2), q0, np.zeros(2))
        self.plant = ArmPlant(self.d, self.truth_dynamics, k, self.params["joint_damping"], state)
        self.controller = GravityPdController(self.d, self.params)
        self.recorder = Recorder(COLUMNS, capacity=int(self.duration_s / self.control_dt) + 8)
        self._tau = hold.copy()

    def step(self) -> None:
        """One control tick; a diverged run does nothing more."""
        if not self.health.ok:
            return
        self._follow(self.changes.apply(self.t))
        s = self.plant.state
        theta_d, dtheta_d = self._reference(self.t)
        command = self.controller.step(ArmMeasurement(s.theta.copy(), s.dtheta.copy(), s.q.copy(), s.dq.copy()),
                                       theta_d, dtheta_d)
        self._tau = command.tau_d
        plus, minus = self.plant.tensions()
        self.recorder.append([self.t, *theta_d, *s.theta, *s.q, *command.tau_d, *command.q_d,
                              plus[0], minus[0], plus[1], minus[1]])
        self.plant.advance(command, self._drag_force(), self.control_dt, self.d.plant_substeps)
        self.t = round(self.t + self.control_dt, 9)
        if not (np.all(np.isfinite(s.theta)) and np.all(np.abs(s.theta) < ANGLE_LIMIT_RAD)):
            self.health.ok = False
            self.health.reason = f"joint angle left ±170 deg at t = {self.t:.3f} s"

    def set_param(self, name: str, value: Any) -> Any:
        """Validate now, apply at the next tick."""
        return self.changes.request(name, value)

    def drag(self, target_world_m: np.ndarray | None) -> None:
        """Pull the tip toward a world point through the drag spring (None releases)."""
        self._target = None if target_world_m is None else np.asarray(target_world_m, dtype=float)

    def snapshot(self) -> Snapshot:
        """Pose, the four cables coloured by tension, signals and the torque gauges."""
        s = self.plant.state
        theta_d, _ = self._reference(self.t)
        plus, minus = self.plant.tensions()
        tip, _ = self.truth_dynamics.tip_and_jacobian(s.theta)
        force = self._drag_force()
        signals = {"theta1_deg": math.degrees(s.theta[0]), "theta1_d_deg": math.degrees(theta_d[0]),
                   "theta2_deg": math.degrees(s.theta[1]), "theta2_d_deg": math.degrees(theta_d[1]),
                   "tau1_nm": float(self._tau[0]), "tau2_nm": float(self._tau[1]),
                   "T1_plus_n": float(plus[0]), "T1_minus_n": float(minus[0]),
                   "T2_plus_n": float(plus[1]), "T2_minus_n": float(minus[1]), "pretension_n": self.d.pretension_n}
        slack = [name for name, value in zip(("T1+", "T1-", "T2+", "T2-"), (*np.ravel([plus, minus], "F"),),
                                             strict=True) if value < self.d.slack_warning_n]
        limits = (self.params["tau_limit1"], self.params["tau_limit2"])
        return Snapshot(
            t=self.t,
            joint_angles_rad={name: float(a) for name, a in zip(self.d.joints, s.theta, strict=True)},
            cables=self._cables(s.theta, plus, minus),
            signals=signals,
            tip_world_m=tip,
            alarms=tuple(f"cable {name} below {self.d.slack_warning_n:g} N" for name in slack),
            gauges=tuple(GaugeView(f"τ{i + 1}", float(self._tau[i]), -limits[i], limits[i], "N·m") for i in range(2)),
            tip_load_kg=self.params["load_kg"],
            drag_force_world_n=None if self._target is None else force,
        )

    def plot_specs(self) -> tuple[PlotSpec, ...]:
        """Both joints against their references, the commanded torques, the four tensions with F0."""
        return (
            PlotSpec("Shoulder θ1 and θ1_d", ("theta1_deg", "theta1_d_deg"), "deg", ("θ1", "θ1_d")),
            PlotSpec("Elbow θ2 and θ2_d", ("theta2_deg", "theta2_d_deg"), "deg", ("θ2", "θ2_d")),
            PlotSpec("Commanded torques", ("tau1_nm", "tau2_nm"), "N·m", ("τ1", "τ2")),
            PlotSpec("Cable tensions", ("T1_plus_n", "T1_minus_n", "T2_plus_n", "T2_minus_n", "pretension_n"), "N",
                     ("T1+", "T1-", "T2+", "T2-", "F0"), dashed=("pretension_n",)),
        )

    def record(self, start: int = 0) -> dict[str, np.ndarray]:
        """Recorded rows from `start`."""
        return self.recorder.rows(start)

    def param_changes(self) -> list[tuple[float, str, Any]]:
        """Live changes applied so far."""
        return self.changes.log()

    def metadata(self) -> dict[str, Any]:
        """What this run is."""
        return {"robot": self.robot, "controller": self.controller_name, "experiment": self.experiment_name,
                "calibration": "none", "seed": None, "control_dt_s": self.control_dt,
                "params": self.params.as_dict(), "column_units": dict(COLUMN_UNITS)}

    def metrics(self) -> dict[str, Any]:
        """Tracking error (both joints), final error, smallest tension, largest commanded torque."""
        rows = self.recorder.rows()
        if not len(rows["t"]):
            return {}
        err = np.degrees(np.abs(np.column_stack([rows["measurement.theta1"] - rows["reference.theta1"],
                                                 rows["measurement.theta2"] - rows["reference.theta2"]])))
        tensions = np.column_stack([rows[c] for c in COLUMNS if c.startswith("truth.T")])
        return {"mae_deg": float(err.mean()), "max_abs_err_deg": float(err.max()),
                "final_err_deg": float(err[-1].max()), "min_tension_n": float(tensions.min()),
                "max_abs_tau_nm": float(np.abs(np.column_stack([rows["command.tau1"], rows["command.tau2"]])).max())}

    # -- internals ------------------------------------------------------------------------------

    def _reference(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        entry, p = self.d.experiments[self.experiment_name], self.params
        start = np.radians(np.array(entry["start_deg"], dtype=float))
        target = np.array([p.si("target1_deg"), p.si("target2_deg")])
        return cosine_move(start, target, p["move_time_s"], t)

    def _drag_force(self) -> np.ndarray:
        if self._target is None:
            return np.zeros(3)
        tip, _ = self.truth_dynamics.tip_and_jacobian(self.plant.state.theta)
        return self.params["drag_stiffness"] * (self._target - tip)

    def _follow(self, applied: list[tuple[str, Any]]) -> None:
        """Rebuild what a change touches: the load's dynamics, the plant's truth, the controller's gains."""
        names = {name for name, _ in applied}
        if "load_kg" in names:
            self.truth_dynamics = self.plant.dynamics = ArmDynamics(build_model(self.d, self.params["load_kg"]),
                                                                    self.d.tip_frame)
        self.plant.stiffness, self.plant.damping = self.params.si("k_true"), self.params["joint_damping"]
        if names:
            self.controller.configure()

    def _cables(self, theta: np.ndarray, plus: np.ndarray, minus: np.ndarray) -> tuple[CableView, ...]:
        """Each pair runs from its motor drum (on the link before the joint) to the top and bottom of its pulley."""
        frames = [np.eye(4), *(m.homogeneous for m in self.truth_dynamics.joint_placements(theta))]
        views = []
        for i, drum in enumerate(self.d.drum_position_m):
            parent, pulley = frames[i], frames[i + 1][:3, 3]
            drum_world = parent[:3, :3] @ drum + parent[:3, 3]
            for sign, tension, label in ((1.0, plus[i], "+"), (-1.0, minus[i], "-")):
                up = sign * parent[:3, 2]
                points = np.array([drum_world + self.d.drum_radius_m[i] * up, pulley + self.d.pulley_radius_m[i] * up])
                views.append(CableView(f"T{i + 1}{label}", points, float(tension), self.d.slack_warning_n,
                                       2.0 * self.d.pretension_n))
        return tuple(views)
