"""One run of the LIMS elbow: plant + sensors + controller + trajectory + disturbances, tick by tick.

The control tick (1 kHz): reference -> sensors -> controller -> drive (after the declared
communication delay) -> plant for one control period (10 drive periods, RK4) -> record.
Parameter changes are queued and applied at the start of the next tick.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import replace
from typing import Any

import numpy as np

from cdm_console import __version__
from cdm_console.control.lims.base import ControllerFactory, LimsController
from cdm_console.control.lims.knowledge import ElbowKnowledge, Measurement
from cdm_console.control.trajectories import Trajectory
from cdm_console.model.lims.cables import FkinModel, HookeCables
from cdm_console.model.lims.description import LimsDescription
from cdm_console.model.lims.drive import DriveCommand
from cdm_console.model.lims.dynamics import ElbowDynamics
from cdm_console.model.lims.sensors import DifferencingEncoder, counts_step, encoder_step, quantise
from cdm_console.params import ParamSet
from cdm_console.sim.batched import SteppedInBatches
from cdm_console.sim.lims import kernel
from cdm_console.sim.lims.metrics import lims_metrics
from cdm_console.sim.lims.params import rig_params
from cdm_console.sim.lims.plant import LimsPlant, PlantConfig, PlantState
from cdm_console.sim.lims.view import LimsView
from cdm_console.sim.loads import HandSpring, Stick
from cdm_console.sim.param_changes import ParamChanges
from cdm_console.sim.recorder import Recorder
from cdm_console.sim.simulation import Health, PlotSpec, Snapshot

COLUMNS = (
    "t",
    "reference.theta_d", "reference.dtheta_d", "reference.ddtheta_d",
    "measurement.theta", "measurement.dtheta", "measurement.q", "measurement.q_m", "measurement.dq_m",
    "measurement.f1", "measurement.f2", "measurement.tau_hat", "measurement.q_tilde",
    "command.q_d", "command.dq_d", "command.u_ff", "command.tau_r", "command.sigma", "command.tau_m",
    "truth.theta", "truth.dtheta", "truth.q", "truth.dq", "truth.f1", "truth.f2", "truth.tau",
    "truth.hand_force", "truth.contact_force",
)

#: Unit of every recorded column (all SI), stored with sessions so exports can label them.
COLUMN_UNITS = {
    "t": "s",
    "reference.theta_d": "rad", "reference.dtheta_d": "rad/s", "reference.ddtheta_d": "rad/s²",
    "measurement.theta": "rad", "measurement.dtheta": "rad/s",
    "measurement.q": "rad", "measurement.q_m": "rad", "measurement.dq_m": "rad/s",
    "measurement.f1": "N", "measurement.f2": "N", "measurement.tau_hat": "N·m", "measurement.q_tilde": "rad",
    "command.q_d": "rad", "command.dq_d": "rad/s", "command.u_ff": "N·m", "command.tau_r": "N·m",
    "command.sigma": "N·m", "command.tau_m": "N·m",
    "truth.theta": "rad", "truth.dtheta": "rad/s", "truth.q": "rad", "truth.dq": "rad/s", "truth.f1": "N",
    "truth.f2": "N", "truth.tau": "N·m", "truth.hand_force": "N", "truth.contact_force": "N",
}

#: Beyond these the run is declared diverged (the mechanism's range is +-90 deg, Assumption 3).
THETA_LIMIT_RAD = math.radians(120.0)
TENSION_LIMIT_N = 5000.0


class LimsSimulation(SteppedInBatches):
    """A LIMS elbow run implementing the `Simulation` protocol."""

    robot = "lims_elbow"

    def __init__(
        self,
        description: LimsDescription,
        controller_factory: ControllerFactory,
        controller_name: str,
        experiment_name: str,
        params: ParamSet,
        knowledge: ElbowKnowledge,
        duration_s: float,
        mae_window_s: tuple[float, float] | None = None,
    ) -> None:
        self.description = description
        self.mae_window_s = mae_window_s
        self.controller_factory = controller_factory
        self.controller_name = controller_name
        self.experiment_name = experiment_name
        self.params = params
        self.knowledge = knowledge
        self.duration_s = duration_s
        self.control_dt = 1.0 / description.joint_loop_hz
        self.view = LimsView(description)
        self.changes = ParamChanges(params)
        #: Plant, sensor and disturbance parameters; every other non-trajectory one belongs to the controller.
        self._rig_names = frozenset(p.name for p in rig_params(description))
        self.reset()

    # -- Simulation protocol -------------------------------------------------------------------

    def reset(self) -> None:
        """Back to t = 0, at static equilibrium on theta_d(0), with the current parameters."""
        self.changes.restart()
        p, d = self.params, self.description
        self.t = 0.0
        self.health = Health()
        self.trajectory = Trajectory(p)
        self._console_hand: np.ndarray | None = None
        self.dynamics = ElbowDynamics(d, p["load_kg"])
        self.view.dynamics = self.dynamics
        config = self._plant_config()
        theta0 = self.trajectory(0.0).theta
        state = PlantState(theta0, 0.0, _static_motor_angle(config, self.dynamics, theta0), 0.0)
        self.plant = LimsPlant(config, self.dynamics, state)
        self.plant.hand = HandSpring(p["hand_stiffness"], p["hand_damping"])
        self.plant.stick = self._make_stick(theta0)
        self.controller: LimsController = self.controller_factory(self.knowledge, self.params, self.control_dt)
        self.controller.reset()
        self.joint_encoder = DifferencingEncoder(encoder_step(p["joint_encoder_bits"]), self.control_dt)
        self.pc_motor_encoder = DifferencingEncoder(counts_step(p["motor_encoder_counts"]), self.control_dt)
        self.delay_line: deque[DriveCommand] = deque()
        self.recorder = Recorder(COLUMNS, capacity=max(1024, int(self.duration_s / self.control_dt) + 8))

    def step(self) -> None:
        """One control tick; a diverged run does nothing more."""
        if not self.health.ok:
            return
        self._follow(self.changes.apply(self.t))
        p, kn, plant = self.params, self.knowledge, self.plant
        t = self.t
        reference = self.trajectory(t)
        self._update_hand(t)
        s = plant.state
        theta_m, dtheta_m = self.joint_encoder.read(s.theta, s.dtheta)
        q_meas, dq_meas = self.pc_motor_encoder.read(s.q, s.dq)
        # The drive reports q in its homed coordinate; the raw reading q_m carries the encoder's unknown
        # offset (plant truth). Controllers use q; the f_kin calibration works on q_m.
        raw = q_meas + self.description.truth["motor_offset"]
        measurement = Measurement(theta_m, dtheta_m, q_meas, dq_meas, raw)
        tau_m = p["tau_m"]
        out = self.controller.step(measurement, reference, tau_m)
        f1, f2 = plant.tensions()
        resolution = p["tension_resolution_n"]
        f1_m, f2_m = quantise(f1, resolution), quantise(f2, resolution)
        tau_hat = -kn.dl_dtheta(theta_m) * (f1_m - f2_m)
        hand_force = float(np.linalg.norm(plant.hand_force())) if plant.hand.target_world_m is not None else 0.0
        contact = plant.stick.contact_force(s.theta, s.dtheta) if plant.stick is not None else 0.0
        q_tilde = q_meas - out.q_d
        self.recorder.append([
            t,
            reference.theta, reference.dtheta, reference.ddtheta,
            theta_m, dtheta_m, q_meas, raw, dq_meas, f1_m, f2_m, tau_hat, q_tilde,
            out.q_d, out.command.dq_d, out.command.torque_offset, out.joint_torque, out.applied_torque, tau_m,
            s.theta, s.dtheta, s.q, s.dq, f1, f2, plant.cable_torque(), hand_force, contact,
        ])
        self.delay_line.append(out.command)
        # The drive acts on the command sent delay_ticks ago (the first one until then).
        command = self.delay_line.popleft() if len(self.delay_line) > self.delay_ticks() else self.delay_line[0]
        plant.advance(command, self.control_dt)
        self.t = plant.t
        self._check_health()

    def _run_compiled(self, n: int) -> bool:
        """Up to n ticks in the compiled tick (`sim.lims.compiled_run`); False where the run cannot take it."""
        from cdm_console.sim.lims import compiled_run  # imports this module

        return compiled_run.run(self, n)

    def delay_ticks(self) -> int:
        """Control periods between a command and the drive acting on it."""
        return round(self.params.si("drive_delay_ms") / self.control_dt)

    def set_param(self, name: str, value: Any) -> Any:
        """Validate now, apply at the next tick; returns the validated value."""
        return self.changes.request(name, value)

    def drag(self, target_world_m: np.ndarray | None) -> None:
        """Console drag handle: pull the tip toward the target (None releases)."""
        self._console_hand = None if target_world_m is None else np.asarray(target_world_m, dtype=float)

    def snapshot(self) -> Snapshot:
        """The current frame: pose, cables coloured by tension, signals, alarms."""
        return self.view.snapshot(self)

    def plot_specs(self) -> tuple[PlotSpec, ...]:
        """θ and θ_d, θ̃, τ̂ with ±τ_m, F1 and F2 with F_0, q̃, σ(τ_R) and τ_R."""
        return self.view.plot_specs()

    def record(self, start: int = 0) -> dict[str, np.ndarray]:
        """Recorded rows from `start`."""
        return self.recorder.rows(start)

    def param_changes(self) -> list[tuple[float, str, Any]]:
        """Live changes applied so far."""
        return self.changes.log()

    def metadata(self) -> dict[str, Any]:
        """What this run is, exactly."""
        return {
            "robot": self.robot,
            "controller": self.controller_name,
            "experiment": self.experiment_name,
            "calibration": self.knowledge.source,
            "seed": None,
            "version": __version__,
            "control_dt_s": self.control_dt,
            "params": self.params.as_dict(),
            "column_units": dict(COLUMN_UNITS),
        }

    def metrics(self) -> dict[str, Any]:
        """Metrics of the run so far (see `lims_metrics`)."""
        return lims_metrics(self.recorder, self.description.slack_limit_n, self.control_dt, self.plant.stick,
                            self.mae_window_s)

    # -- internals ------------------------------------------------------------------------------

    def _follow(self, applied: list[tuple[str, Any]]) -> None:
        """Rebuild what the applied changes touch: the load's dynamics, the plant, the trajectory, the controller."""
        if not applied:
            return
        plant_changed = trajectory_changed = controller_changed = load_changed = False
        for name, _ in applied:
            group = self.params.declarations[name].group
            load_changed |= name == "load_kg"
            trajectory_changed |= group == "trajectory"
            plant_changed |= group in ("plant truth", "non-idealities", "disturbance", "load")
            controller_changed |= name not in self._rig_names and group != "trajectory"
        if load_changed:
            self.dynamics = ElbowDynamics(self.description, self.params["load_kg"])
            self.plant.dynamics = self.view.dynamics = self.dynamics
        if plant_changed:
            self._reconfigure_plant()
        if trajectory_changed:
            self.trajectory = Trajectory(self.params)
        if controller_changed:
            self.controller.configure()

    def _plant_config(self) -> PlantConfig:
        p, d = self.params, self.description
        return PlantConfig(
            fkin=true_fkin(p, d),
            cables=HookeCables(p.si("k_true"), d.pretension_n),
            rho_m=d.rho_m,
            drum_inertia_kgm2=d.drum_inertia_kgm2,
            damping_nms=p["damping_nms"],
            joint_coulomb_nm=p["joint_coulomb_nm"],
            motor_coulomb_nm=p["motor_coulomb_nm"],
            drive_period_s=1.0 / d.drive_hz,
            plant_steps_per_drive=p["plant_substeps"] * round(d.plant_hz / d.drive_hz),
            motor_encoder_step_rad=counts_step(p["motor_encoder_counts"]),
        )

    def _reconfigure_plant(self) -> None:
        p = self.params
        self.plant.config = replace(self._plant_config(), motor_held=self.plant.config.motor_held)
        self.plant.hand.stiffness_n_per_m = p["hand_stiffness"]
        self.plant.hand.damping_n_s_per_m = p["hand_damping"]
        if not p["stick_enabled"]:
            self.plant.stick = None
        elif self.plant.stick is None or self.plant.stick.angle_rad != math.radians(p["stick_angle_deg"]) or \
                self.plant.stick.packed[kernel.STICK_STIFFNESS] != p["stick_stiffness"]:
            self.plant.stick = self._make_stick(self.plant.state.theta)
        else:
            self.plant.stick.break_force_n = p["stick_break_n"]
        self.joint_encoder.step = encoder_step(p["joint_encoder_bits"])
        self.pc_motor_encoder.step = counts_step(p["motor_encoder_counts"])

    def _make_stick(self, theta_now: float) -> Stick | None:
        p = self.params
        if not p["stick_enabled"]:
            return None
        angle = math.radians(p["stick_angle_deg"])
        _, dtip = self.dynamics.tip_kinematics(angle)
        return Stick(angle, float(np.linalg.norm(dtip)), p["stick_break_n"], blocks_decreasing=theta_now >= angle,
                     stiffness_n_per_m=p["stick_stiffness"])

    def console_hand(self) -> np.ndarray | None:
        """Where the console's drag pulls the tip (None when nobody drags)."""
        return self._console_hand

    def scripted_hand_active(self) -> bool:
        """Whether the scripted hand of Experiment 4 pulls at some time."""
        return self.params["drag_amplitude_deg"] > 0.0

    def hand_target(self, t: float) -> np.ndarray | None:
        """The hand at time t: the console's drag wins; otherwise the scripted hand of Experiment 4 (if any)."""
        if self._console_hand is not None:
            return self._console_hand
        p = self.params
        amplitude = math.radians(p["drag_amplitude_deg"])
        phase = (t - p["drag_start_s"]) / p["drag_period_s"]
        if amplitude <= 0.0 or not 0.0 <= phase <= 1.0:
            return None
        hand_angle = amplitude * math.sin(2.0 * math.pi * phase)
        return self.dynamics.tip_kinematics(hand_angle)[0]

    def _update_hand(self, t: float) -> None:
        self.plant.hand.target_world_m = self.hand_target(t)

    def _check_health(self) -> None:
        s = self.plant.state
        values = (s.theta, s.dtheta, s.q, s.dq)
        reason = ""
        if not all(math.isfinite(v) for v in values):
            reason = "state is not finite"
        elif abs(s.theta) > THETA_LIMIT_RAD:
            reason = f"|theta| = {math.degrees(abs(s.theta)):.0f} deg beyond {math.degrees(THETA_LIMIT_RAD):.0f} deg"
        elif max(self.plant.tensions()) > TENSION_LIMIT_N:
            reason = f"cable tension above {TENSION_LIMIT_N:g} N"
        if reason:
            self.health.ok = False
            self.health.reason = f"diverged at t = {self.t:.3f} s: {reason}; run paused, record kept"
            self.health.events.append(self.health.reason)


def true_fkin(params: ParamSet, description: LimsDescription) -> FkinModel:
    """The plant's true kinematics from the run's truth parameters."""
    return FkinModel(
        description.n_segments,
        description.d_m,
        description.rho_m,
        scale=params["true_fkin_scale"],
        offset_m=params.si("true_fkin_offset_mm"),
        ripple_m=params.si("true_fkin_ripple_mm"),
    )


def _static_motor_angle(config: PlantConfig, dynamics: ElbowDynamics, theta: float) -> float:
    """Motor angle at which the taut cables hold the link still against gravity at theta."""
    torque = dynamics.stored_gravity(theta)
    tension_difference = torque / (config.rho_m * config.fkin.dfkin(theta))
    deformation = tension_difference / (2.0 * config.cables.stiffness_n_per_m)
    return config.fkin.fkin(theta) + deformation / config.rho_m
