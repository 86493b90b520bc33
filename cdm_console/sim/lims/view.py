"""What the console draws for the LIMS elbow: pose, the two cables along their routing, signals, plots."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from cdm_console.model.lims.description import LimsDescription
from cdm_console.model.lims.dynamics import ElbowDynamics
from cdm_console.sim.simulation import CableView, GaugeView, ObstacleView, PlotSpec, Snapshot

if TYPE_CHECKING:
    from cdm_console.sim.lims.simulation import LimsSimulation

#: Cable routing points (x, z in metres): on the base (drum side, fixed pulley) and on the forearm.
DRUM_Z = -0.26
FIXED_PULLEY_Z = -0.05
MOVING_PULLEY_X = 0.0


class LimsView:
    """Turns the run's state into a `Snapshot` (cheap; called at the console's frame rate)."""

    def __init__(self, description: LimsDescription) -> None:
        self.description = description
        self.dynamics: ElbowDynamics | None = None
        d, rho = description.d_m, description.rho_m
        self._routing = tuple((np.array([side * rho, 0.0, DRUM_Z]), np.array([side * d, 0.0, FIXED_PULLEY_Z]),
                               np.array([side * d, 0.0, FIXED_PULLEY_Z]) + np.array([0.0, 0.0, 0.004]),
                               np.array([MOVING_PULLEY_X, 0.0, side * d])) for side in (-1.0, 1.0))
        """Per cable: the drum point, the fixed pulley, the point just above it (world) and the movable pulley
        (on the forearm)."""

    def _forearm_points(self, theta: float, *xz: tuple[float, float]) -> list[np.ndarray]:
        assert self.dynamics is not None
        return self.dynamics.forearm_points(theta, *(np.array([x, 0.0, z]) for x, z in xz))

    def cable_polylines(self, theta: float) -> tuple[np.ndarray, np.ndarray]:
        """World polylines of cable 1 and cable 2: drum -> fixed pulley -> movable pulley."""
        assert self.dynamics is not None
        moving = self.dynamics.forearm_points(theta, *(pulley for *_, pulley in self._routing))
        line1, line2 = (np.stack([drum, fixed, pulley, top])
                        for (drum, fixed, top, _), pulley in zip(self._routing, moving, strict=True))
        return line1, line2

    def snapshot(self, sim: LimsSimulation) -> Snapshot:
        """The frame for the console."""
        assert self.dynamics is not None
        rec, d = sim.recorder, self.description
        s = sim.plant.state
        f1, f2 = sim.plant.tensions()
        line1, line2 = self.cable_polylines(s.theta)
        high = 2.0 * d.pretension_n + 10.0
        cables = (
            CableView("cable 1", line1, f1, d.slack_limit_n, high),
            CableView("cable 2", line2, f2, d.slack_limit_n, high),
        )
        tip, _ = self.dynamics.tip_kinematics(s.theta)
        tau_m = sim.params["tau_m"]
        signals = {
            "theta_deg": math.degrees(rec.last("measurement.theta")),
            "theta_d_deg": math.degrees(rec.last("reference.theta_d")),
            "err_deg": math.degrees(rec.last("measurement.theta") - rec.last("reference.theta_d")),
            "tau_hat_nm": rec.last("measurement.tau_hat"),
            "tau_m_nm": tau_m,
            "minus_tau_m_nm": -tau_m,
            "f1_n": rec.last("measurement.f1"),
            "f2_n": rec.last("measurement.f2"),
            "f0_n": d.slack_limit_n,
            "q_tilde_deg": math.degrees(rec.last("measurement.q_tilde")),
            "tau_r_nm": rec.last("command.tau_r"),
            "sigma_nm": rec.last("command.sigma"),
            "hand_force_n": rec.last("truth.hand_force"),
            "contact_force_n": rec.last("truth.contact_force"),
            "load_kg": sim.params["load_kg"],
        }
        alarms = []
        if abs(signals["tau_hat_nm"]) > tau_m:
            alarms.append(f"|τ̂| = {abs(signals['tau_hat_nm']):.2f} N·m exceeds τ_m = {tau_m:g} N·m")
        for name, tension in (("cable 1", f1), ("cable 2", f2)):
            if tension <= 0.0:
                alarms.append(f"{name} slack")
            elif tension < d.slack_limit_n:
                alarms.append(f"{name} at {tension:.1f} N, below F_0 = {d.slack_limit_n:g} N")
        if sim.plant.stick is not None and sim.plant.stick.broken:
            alarms.append("stick broken")
        if not sim.health.ok:
            alarms.append(sim.health.reason)
        hand = sim.plant.hand
        return Snapshot(
            sim.t, self.dynamics.urdf_joint_angles(s.theta), cables, signals, tip, tuple(alarms),
            gauges=(GaugeView("τ̂", signals["tau_hat_nm"], -tau_m, tau_m, "N·m"),),
            obstacles=self._obstacles(sim, signals["contact_force_n"]),
            tip_load_kg=sim.params["load_kg"],
            drag_force_world_n=None if hand.target_world_m is None else sim.plant.hand_force(),
        )

    def _obstacles(self, sim: LimsSimulation, contact_force_n: float) -> tuple[ObstacleView, ...]:
        """The stick, drawn as a stop across the link's path where the link meets it (toward the camera)."""
        stick = sim.plant.stick
        if stick is None:
            return ()
        toward_camera = np.array([0.0, -0.03, 0.0])
        inner, outer = self._forearm_points(stick.angle_rad, (0.18, 0.0), (0.27, 0.0))
        inner, outer = inner + toward_camera, outer + toward_camera
        return (ObstacleView("stick", np.stack([inner, outer]), contact_force_n, stick.break_force_n, stick.broken),)

    def plot_specs(self) -> tuple[PlotSpec, ...]:
        """The live plots of the LIMS console."""
        return (
            PlotSpec("θ and θ_d", ("theta_deg", "theta_d_deg"), "deg", ("θ", "θ_d")),
            PlotSpec("θ̃", ("err_deg",), "deg", ("θ̃",)),
            PlotSpec("τ̂ and ±τ_m", ("tau_hat_nm", "tau_m_nm", "minus_tau_m_nm"), "N·m", ("τ̂", "τ_m", "−τ_m"),
                     dashed=("tau_m_nm", "minus_tau_m_nm")),
            PlotSpec("Cable tensions", ("f1_n", "f2_n", "f0_n"), "N", ("F1", "F2", "F_0"), dashed=("f0_n",)),
            PlotSpec("q̃", ("q_tilde_deg",), "deg", ("q̃",)),
            PlotSpec("σ(τ_R) and τ_R", ("sigma_nm", "tau_r_nm"), "N·m", ("σ(τ_R)", "τ_R")),
        )
