"""The compiled CDSM plant (numba): every plant step of one control tick in one call.

`cable_forces`: cable geometry and capstan ratios (routing_kernel), input tensions from the lumped
input-side elasticity, and the generalised joint force J tau0 + external - F q_dot.
`forward_dynamics` (model/planar_rigid_body.py): the joint accelerations from the rigid-body terms
identified from Pinocchio when the plant was built (and checked there against its aba).
`euler_update`: the slider dynamics and the semi-implicit Euler update.
"""

from __future__ import annotations

import numpy as np

from cdm_console.jit import njit
from cdm_console.model.cdsm.routing_kernel import evaluate_routing
from cdm_console.model.planar_rigid_body import forward_dynamics
from cdm_console.sim.small_linalg import matvec


@njit(cache=True)
def input_tensions(stretch, rate, stiffness, damping):  # pragma: no cover - compiled
    """max(0, k delta + c delta_dot) for a taut cable, 0 when slack (delta <= 0)."""
    out = np.empty(stretch.shape[0])
    for i in range(stretch.shape[0]):
        value = stiffness * stretch[i] + damping * rate[i]
        out[i] = value if (stretch[i] > 0.0 and value > 0.0) else 0.0
    return out


@njit(cache=True)
def cable_forces(q, v, x, xd, external_torque, friction, lengths, bodies, local, entry, mu, v_sat, free_length,
                 stiffness, damping):  # pragma: no cover - compiled
    """(input tensions, generalised joint force J tau0 + external - F q_dot) at the state (q, v, x, xd)."""
    routed = evaluate_routing(q, v, lengths, bodies, local, entry, mu, v_sat, False)
    cable_len, cable_rate, jac = routed[5], routed[6], routed[8]
    tension = input_tensions(cable_len + x - free_length, cable_rate + xd, stiffness, damping)
    return tension, matvec(jac, tension) + external_torque - friction * v


@njit(cache=True)
def euler_update(q, v, x, xd, acc, slider_force, tension, dt, slider_mass, slider_damping):  # pragma: no cover
    """Semi-implicit Euler in place: joints with `acc`, sliders with M x_ddot = F - tau0 - C x_dot."""
    for j in range(q.shape[0]):
        v[j] += dt * acc[j]
        q[j] += dt * v[j]
    for i in range(x.shape[0]):
        xd[i] += dt * (slider_force[i] - tension[i] - slider_damping * xd[i]) / slider_mass
        x[i] += dt * xd[i]


@njit(cache=True, aot=("f8[::1](f8[:], f8[:], f8[:], f8[:], i8, f8, f8[:], f8[:], f8, f8[:], i8[:,:], f8[:,:,:], "
                       "f8[:,:], f8, f8, f8[:], f8, f8, f8, f8[:], f8, f8)",))
def advance(q, v, x, xd, steps, dt, slider_force, external_torque, friction, lengths, bodies, local, entry, mu,
            v_sat, free_length, stiffness, damping, gravity, pi_rb, slider_mass, slider_damping):  # pragma: no cover
    """`steps` plant steps of `dt` in place under constant slider forces; the last step's input tensions."""
    tension = np.zeros(x.shape[0])
    for _ in range(steps):
        tension, force = cable_forces(q, v, x, xd, external_torque, friction, lengths, bodies, local, entry, mu,
                                      v_sat, free_length, stiffness, damping)
        acc = forward_dynamics(lengths, gravity, pi_rb, q, v, force)
        euler_update(q, v, x, xd, acc, slider_force, tension, dt, slider_mass, slider_damping)
    return tension
