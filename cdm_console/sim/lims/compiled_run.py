"""Pack a LIMS run for the compiled tick (`sim.lims.tick`), run many ticks, and unpack it again.

Only runs the compiled tick can reproduce bit for bit are packed: a built-in controller with f_kin
kinematics (`control.lims.compiled.pack`), an analytic reference, and no console drag. Everything
else (plug-in controllers, saved calibrations, waypoints, a dragging operator) takes the Python
tick. After `run` the Python objects hold the state again, so either tick can follow the other.
"""

from __future__ import annotations

from collections import deque
from typing import TYPE_CHECKING

import numpy as np

from cdm_console.control.lims import compiled
from cdm_console.model.lims.drive import DriveCommand
from cdm_console.sim.lims import tick
from cdm_console.sim.lims.plant import NO_STICK
from cdm_console.sim.lims.simulation import TENSION_LIMIT_N, THETA_LIMIT_RAD

if TYPE_CHECKING:
    from cdm_console.sim.lims.simulation import LimsSimulation


def run(sim: LimsSimulation, n: int) -> bool:
    """Advance `sim` by up to n ticks with the compiled tick; False (nothing done) if it cannot."""
    packed = compiled.pack(sim.controller)
    analytic = sim.trajectory.analytic
    if (packed is None or analytic is None or sim.console_hand() is not None
            or len(sim.delay_line) >= tick.DELAY_CAPACITY):
        return False
    kind, gains, control, knowledge = packed
    plant = sim.plant
    constants, series = plant.constants()
    s = plant.state
    x = np.array([s.theta, s.dtheta, s.q, s.dq])
    delay = np.zeros((tick.DELAY_CAPACITY, 5))
    for i, c in enumerate(sim.delay_line):
        delay[i] = (c.q_d, c.dq_d, c.torque_offset, c.k1, c.k2)
    delay_state = np.array([0, len(sim.delay_line)])
    recorder = sim.recorder
    recorder.reserve(recorder.length + n)
    stick = plant.stick.packed if plant.stick is not None else NO_STICK
    joint, motor = sim.joint_encoder, sim.pc_motor_encoder
    sensors = np.array([joint.step, joint.last, float(joint.has_last), motor.step, motor.last, float(motor.has_last)])
    done, t = tick.run_ticks(n, sim.t, x, np.array(analytic, dtype=float), kind, gains, control, knowledge,
                             _rig(sim), sensors, delay, delay_state, _hands(sim, n), recorder.data,
                             recorder.length, constants, series, stick, plant.encoder)
    joint.last, joint.has_last = float(sensors[tick.J_LAST]), bool(sensors[tick.J_HAS_LAST])
    motor.last, motor.has_last = float(sensors[tick.M_LAST]), bool(sensors[tick.M_HAS_LAST])
    recorder.length += done
    s.theta, s.dtheta, s.q, s.dq = (float(v) for v in x)
    plant.t = sim.t = t
    if plant.stick is not None:
        plant.stick.note_break()
    compiled.unpack(sim.controller, kind, control)
    head, count = (int(v) for v in delay_state)
    sim.delay_line = deque(DriveCommand(*(float(v) for v in delay[(head + i) % tick.DELAY_CAPACITY]))
                           for i in range(count))
    sim._check_health()
    return True


def _rig(sim: LimsSimulation) -> np.ndarray:
    """The run's constants for this call (parameters change only between calls)."""
    p, cfg, kn = sim.params, sim.plant.config, sim.knowledge
    rig = np.zeros(tick.RIG_SIZE)
    rig[tick.R_TAU_M] = p["tau_m"]
    rig[tick.R_MOTOR_OFFSET] = sim.description.truth["motor_offset"]
    rig[tick.R_TENSION_RESOLUTION] = p["tension_resolution_n"]
    rig[tick.R_STIFFNESS], rig[tick.R_PRETENSION] = cfg.cables.stiffness_n_per_m, cfg.cables.pretension_n
    rig[tick.R_RHO] = cfg.rho_m
    rig[[tick.R_FK_AMPLITUDE, tick.R_FK_OFFSET, tick.R_FK_RIPPLE]] = cfg.fkin.coefficients
    rig[tick.R_HAND_STIFFNESS] = sim.plant.hand.stiffness_n_per_m
    rig[tick.R_HAND_DAMPING] = sim.plant.hand.damping_n_s_per_m
    rig[tick.R_KN_SEGMENTS], rig[tick.R_KN_D] = kn.n_segments, kn.d_m
    rig[tick.R_THETA_LIMIT], rig[tick.R_TENSION_LIMIT] = THETA_LIMIT_RAD, TENSION_LIMIT_N
    rig[tick.R_DELAY_TICKS] = sim.delay_ticks()
    rig[tick.R_PERIODS] = round(sim.control_dt / cfg.drive_period_s)
    rig[tick.R_SUBSTEPS] = cfg.plant_steps_per_drive
    rig[tick.R_DRIVE_PERIOD], rig[tick.R_CONTROL_DT] = cfg.drive_period_s, sim.control_dt
    return rig


def _hands(sim: LimsSimulation, n: int) -> np.ndarray:
    """(active, x, z) of the scripted hand at each of the next n ticks (Pinocchio's tip, as the Python tick)."""
    hands = np.zeros((n, 3))
    if not sim.scripted_hand_active():
        return hands
    cfg = sim.plant.config
    periods = round(sim.control_dt / cfg.drive_period_s)
    t = sim.t
    for i in range(n):
        target = sim.hand_target(t)
        if target is not None:
            hands[i] = (1.0, target[0], target[2])
        for _ in range(periods):  # the plant kernel's clock, step by step
            t += cfg.drive_period_s
    return hands

