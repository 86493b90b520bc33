"""The simulated CDSM: Pinocchio arm, elastic multi-segment cables and six ball-screw drives.

State: joint angles q and rates, slider positions x (reel-in positive, x = D * motor angle) and
rates. Each cable is inextensible along its route and elastic at its input side (rope plus load
cell lumped): input tension tau0 = max(0, k*delta + c*delta_dot), delta = l(q) + x - l_free.
Segment tensions follow by capstan friction (routing.py), the generalised joint force is
J tau0 + external - F q_dot, and the joint accelerations are those of the model built from the URDF
with Pinocchio: its rigid-body terms are identified from Pinocchio's rnea and checked there against
its crba and aba (model/planar_rigid_body.py) the first time a plant is built from this URDF and
these links, and stored (model/derived_store.py); they are evaluated compiled at every
plant step (the plant's pi is the truth; the controllers keep their own estimate). Each slider
obeys eq. (8)-(9): tau_m = D tau0 + (J_m + J_s) theta_ddot + D (M_T x_ddot + C_T x_dot), read
with x positive where the cable is reeled in (the paper's minus sign is its direction
convention; with it the slider terms would add energy). Semi-implicit Euler; all plant
steps of a tick run in one compiled call (plant_kernel.py).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from cdm_console.model.cdsm.description import CdsmDescription
from cdm_console.model.cdsm.dynamics import build_model, identified_arm
from cdm_console.model.cdsm.regressor import GRAVITY_M_S2
from cdm_console.model.cdsm.routing import CableRouting, CableState
from cdm_console.sim.cdsm.plant_kernel import advance

if TYPE_CHECKING:
    import pinocchio as pin


@dataclass
class PlantState:
    """Everything the plant integrates."""

    q: np.ndarray
    v: np.ndarray
    x: np.ndarray
    xd: np.ndarray


class CdsmPlant:
    """Advance the true robot under six motor torques."""

    def __init__(self, desc: CdsmDescription, routing: CableRouting, joint_friction: float, *,
                 cable_stiffness: float, plant_step_s: float) -> None:
        self.desc = desc
        self.routing = routing
        self.friction = joint_friction
        self.lengths = np.array(desc.arm.lengths_m)
        self.rigid_body, self._links = identified_arm(desc)
        self.k = cable_stiffness
        self.c = desc.cable_damping
        self.dt = plant_step_s
        act = desc.actuator
        self.lead = act.lead_m_per_rad
        self.mass = act.reflected_mass_kg
        self.damping = act.slider_damping
        self.state = PlantState(np.zeros(3), np.zeros(3), np.zeros(6), np.zeros(6))
        self.free_length = np.zeros(6)
        self.tension = np.zeros(6)
        self.cables: CableState = routing.evaluate(np.zeros(3), np.zeros(3), desc.arm.lengths_m)
        self.external_torque = np.zeros(3)

    @cached_property
    def model(self) -> pin.Model:
        """The Pinocchio model the plant's rigid-body terms were identified from (built on first use)."""
        return build_model(self.desc)

    @cached_property
    def data(self) -> pin.Data:
        """The model's workspace."""
        return self.model.createData()

    @property
    def pi(self) -> np.ndarray:
        """The true dynamic parameters pi (A5), read from the plant's Pinocchio model, and its friction."""
        pi = self._links.copy()
        pi[12] = self.friction
        return pi

    def gravity(self, q: np.ndarray) -> np.ndarray:
        """g(q), the joint torques that hold the arm against gravity (Pinocchio)."""
        import pinocchio as pin

        return pin.computeGeneralizedGravity(self.model, self.data, np.asarray(q, dtype=float)).copy()

    def reset(self, q: np.ndarray, tensions: np.ndarray) -> None:
        """At rest at q with the given input tensions (the sliders pre-stretch the cables)."""
        self.cables = self.routing.evaluate(q, np.zeros(3), self.desc.arm.lengths_m)
        self.free_length = self.cables.cable_lengths_m.copy()
        self.state = PlantState(q.astype(float).copy(), np.zeros(3), tensions / self.k, np.zeros(6))
        self.tension = tensions.copy()

    def advance(self, motor_torque: np.ndarray, duration_s: float) -> None:
        """Integrate for `duration_s` holding the motor torques (zero-order hold)."""
        steps = max(1, round(duration_s / self.dt))
        dt = duration_s / steps
        s, r = self.state, self.routing
        tension = advance(s.q, s.v, s.x, s.xd, steps, dt, motor_torque / self.lead, self.external_torque,
                          self.friction, self.lengths, r.bodies, r.local_m, r.entry_dirs, float(r.mu),
                          float(r.v_sat_m_s), self.free_length, self.k, self.c, GRAVITY_M_S2, self.rigid_body,
                          self.mass, self.damping)
        self.tension = tension
        self.cables = r.evaluate(s.q, s.v, self.desc.arm.lengths_m)
