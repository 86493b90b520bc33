"""The simulated LIMS elbow rig: Pinocchio link + Hooke cables + motor drum + drive, integrated in time.

State x = (theta, dtheta, q, dq), q the true motor angle in the drive's homed coordinate. Each
drive period the drive computes its torque from its motor encoder; the plant then advances with
classic RK4 at the plant rate (a whole number of plant steps per drive period):

    J(th) th'' + B0 th' + h(th, th') = -(dl/dth)(F1 - F2) + tau_ext - tau_coulomb
    J_rho q''                        = u - rho (F1 - F2) - u_coulomb

The loop itself runs compiled (`sim.lims.kernel`); this class owns the truth and packs it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from cdm_console.model.lims.cables import FkinModel, HookeCables, cable_tensions
from cdm_console.model.lims.drive import DriveCommand, pack
from cdm_console.model.lims.dynamics import ElbowDynamics
from cdm_console.sim.lims import kernel
from cdm_console.sim.loads import HandSpring, Stick

NO_STICK = np.zeros(kernel.STICK_SIZE)


@dataclass(frozen=True)
class PlantConfig:
    """The true rig: what only the plant knows (SI)."""

    fkin: FkinModel
    cables: HookeCables
    rho_m: float
    drum_inertia_kgm2: float
    damping_nms: float
    joint_coulomb_nm: float = 0.0
    motor_coulomb_nm: float = 0.0
    coulomb_velocity_rad_s: float = 1e-3
    """Velocity scale of the smoothed Coulomb law tanh(v / scale)."""
    drive_period_s: float = 1e-4
    plant_steps_per_drive: int = 1
    motor_encoder_step_rad: float = 0.0
    """Resolution of the drive's motor encoder (0 = ideal)."""
    motor_held: bool = False
    """Lock the motor (q'' = 0, q' = 0): used for the energy-conservation check."""

    def packed(self) -> np.ndarray:
        """The constants in the order the kernel reads them."""
        fk = self.fkin
        out = np.zeros(kernel.PLANT_SIZE)
        out[kernel.RHO] = self.rho_m
        out[kernel.DRUM_INERTIA] = self.drum_inertia_kgm2
        out[kernel.DAMPING] = self.damping_nms
        out[kernel.STIFFNESS] = self.cables.stiffness_n_per_m
        out[kernel.PRETENSION] = self.cables.pretension_n
        out[kernel.FK_AMPLITUDE] = (1.0 + fk.scale) * 2.0 * fk.n_segments * fk.d_m / fk.rho_m
        out[kernel.FK_OFFSET] = fk.offset_m / fk.rho_m
        out[kernel.FK_RIPPLE] = fk.ripple_m / fk.rho_m
        out[kernel.JOINT_COULOMB] = self.joint_coulomb_nm
        out[kernel.MOTOR_COULOMB] = self.motor_coulomb_nm
        out[kernel.COULOMB_VELOCITY] = self.coulomb_velocity_rad_s
        out[kernel.MOTOR_HELD] = float(self.motor_held)
        return out


@dataclass
class PlantState:
    """(theta, dtheta, q, dq) in SI; q is the true motor angle, without the encoder offset."""

    theta: float
    dtheta: float
    q: float
    dq: float


@dataclass
class LimsPlant:
    """Integrates the rig between control ticks; owns the truth."""

    config: PlantConfig
    dynamics: ElbowDynamics
    state: PlantState
    hand: HandSpring = field(default_factory=HandSpring)
    stick: Stick | None = None
    t: float = 0.0

    def __post_init__(self) -> None:
        self.encoder = np.zeros(3)
        """The drive's motor encoder state (step, last reading, has-last), updated by the kernel."""
        self._packed: tuple[object, object, np.ndarray, np.ndarray] | None = None

    def tensions(self) -> tuple[float, float]:
        """True cable tensions (F1, F2) now."""
        s, cfg = self.state, self.config
        return cable_tensions(cfg.cables.stiffness_n_per_m, cfg.cables.pretension_n, cfg.rho_m,
                              s.q - cfg.fkin.fkin(s.theta))

    def cable_torque(self) -> float:
        """True joint torque produced by the cables now (N·m)."""
        f1, f2 = self.tensions()
        return self.config.rho_m * self.config.fkin.dfkin(self.state.theta) * (f1 - f2)

    def hand_force(self) -> np.ndarray:
        """Force the hand spring applies on the tip now (N, world)."""
        s = self.state
        tip, dtip = self.dynamics.tip_kinematics(s.theta)
        return self.hand.force(tip, dtip * s.dtheta)

    def constants(self) -> tuple[np.ndarray, np.ndarray]:
        """Packed config and series, rebuilt only when the config or the dynamics object changed."""
        if self._packed is None or self._packed[0] is not self.config or self._packed[1] is not self.dynamics:
            series = self.dynamics.series
            packed_series = kernel.pack_series(series.inertia, series.gravity, series.coriolis,
                                               series.tip_x, series.tip_z)
            self._packed = (self.config, self.dynamics, self.config.packed(), packed_series)
            self.encoder[kernel.ENC_STEP] = self.config.motor_encoder_step_rad
        return self._packed[2], self._packed[3]

    def advance(self, command: DriveCommand, duration_s: float) -> None:
        """Latch `command` in the drive and integrate for `duration_s` (a whole number of drive periods)."""
        cfg = self.config
        plant, series = self.constants()
        target = self.hand.target_world_m
        hand = np.zeros(5) if target is None else np.array(
            [1.0, target[0], target[2], self.hand.stiffness_n_per_m, self.hand.damping_n_s_per_m])
        s = self.state
        x = np.array([s.theta, s.dtheta, s.q, s.dq])
        self.t = kernel.advance(x, self.t, round(duration_s / cfg.drive_period_s), cfg.plant_steps_per_drive,
                                cfg.drive_period_s, pack(command), plant, series, hand,
                                self.stick.packed if self.stick is not None else NO_STICK, self.encoder)
        s.theta, s.dtheta, s.q, s.dq = (float(v) for v in x)
        if self.stick is not None:
            self.stick.note_break()

    def mechanical_energy(self) -> float:
        """Kinetic + gravitational + cable strain energy (J), from live Pinocchio; conserved without
        damping, friction or input."""
        s, cfg = self.state, self.config
        inertia, _ = self.dynamics.terms(s.theta, 0.0)
        kinetic = 0.5 * inertia * s.dtheta**2 + 0.5 * cfg.drum_inertia_kgm2 * s.dq**2
        strain = cfg.cables.elastic_energy(cfg.rho_m * (s.q - cfg.fkin.fkin(s.theta)))
        return kinetic + self.dynamics.potential_energy(s.theta) + strain
