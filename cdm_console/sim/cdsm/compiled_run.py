"""Pack a CDSM charging run for the compiled tick (`sim.cdsm.tick_kernel`), run many ticks, and unpack it again.

Only the built-in controllers are packed (`control.cdsm.compiled.pack`), and only where numpy's own BLAS
and LAPACK can be called (`numpy_blas.addresses`); anything else takes the Python tick. Parameters are read
at every call, so a change applied at a call's first tick holds for all of its ticks. After a call the
Python objects hold the state again, so either tick can follow the other; a tick only Python can do
(numpy's SVD raising) is done by `step`, and a diverging run is stopped and worded by `_check_health`.
"""

from __future__ import annotations

from functools import cache
from typing import TYPE_CHECKING

import numpy as np

from cdm_console.control.cdsm import compiled
from cdm_console.control.cdsm.numpy_blas import addresses, svd_workspace
from cdm_console.model.cdsm.regressor import GRAVITY_M_S2
from cdm_console.sim.cdsm import tick_kernel as k

if TYPE_CHECKING:
    from cdm_console.sim.cdsm.simulation import CdsmSimulation


def run(sim: CdsmSimulation, n: int) -> bool:
    """Advance `sim` by up to n ticks with the compiled tick; False (nothing done) if it cannot."""
    fns = addresses()
    packed = None if fns is None else compiled.pack(sim.high, sim.low, sim.distributor)
    if packed is None or tuple(getattr(sim.high, "lengths_m", sim.desc.arm.lengths_m)) != tuple(sim.desc.arm.lengths_m):
        return False
    while n > 0 and sim.health.ok:
        done, status = _call(sim, fns, packed, n)
        compiled.unpack(sim.high, sim.low, sim.distributor, packed)
        n -= done
        if status == k.DIVERGED:
            sim._check_health()
        elif status == k.PYTHON:
            sim.step()
            n -= 1
            packed = compiled.pack(sim.high, sim.low, sim.distributor)  # the state (and gains) the step left
    return True


def _call(sim: CdsmSimulation, fns: np.ndarray, packed: tuple[np.ndarray, ...], n: int) -> tuple[int, int]:
    """One kernel call of up to n ticks; (ticks done, status)."""
    law, high, pi_low, pi_high, low, low_state, istate = packed
    plant, s, nominal, truth = sim.plant, sim.plant.state, sim.nominal_routing, sim.plant.routing
    recorder = sim.recorder
    recorder.reserve(recorder.length + n)
    q_prev, x_prev = sim._q_prev.astype(float), sim._x_prev.astype(float)
    external = np.ascontiguousarray(plant.external_torque, dtype=float)
    done, t, status = k.run_ticks(
        n, sim.t, fns, _workspace(), _rig(sim), _path(sim), np.array(sim.desc.arm.lengths_m), law, high, pi_low,
        pi_high, low, low_state, istate, sim.distributor._sets, sim.distributor._sizes, nominal.bodies,
        nominal.local_m, nominal.entry_dirs, truth.bodies, truth.local_m, truth.entry_dirs, plant.rigid_body,
        np.asarray(sim.pi_true, dtype=float), s.q, s.v, s.x, s.xd, plant.tension, plant.free_length, external,
        q_prev, x_prev, *sim.reference_arrays(), recorder.data, recorder.length)
    recorder.length += done
    sim.t = t
    sim._q_prev, sim._x_prev = q_prev, x_prev
    if done:
        plant.cables = truth.evaluate(s.q, s.v, sim.desc.arm.lengths_m)
    return done, status


@cache
def _workspace() -> int:
    """The SVD workspace numpy queries for the 3 x 6 Jacobian (once a process)."""
    return svd_workspace(addresses(), 3, 6)


def _rig(sim: CdsmSimulation) -> np.ndarray:
    """The run's constants for this call (live parameters change only between calls)."""
    p, plant, act, nominal_act = sim.params, sim.plant, sim.desc.actuator, sim.low.actuator
    rig = np.zeros(k.RIG_SIZE)
    steps = max(1, round(sim.control_dt / plant.dt))
    rig[k.R_DT], rig[k.R_PLANT_STEPS], rig[k.R_PLANT_DT] = sim.control_dt, steps, sim.control_dt / steps
    rig[k.R_JOINT_QUANTUM], rig[k.R_MOTOR_QUANTUM] = sim._joint_quantum, sim._motor_quantum
    rig[k.R_TENSION_QUANTUM] = sim._tension_quantum
    rig[k.R_LEAD], rig[k.R_SLIDER_MASS], rig[k.R_SLIDER_DAMPING] = act.lead_m_per_rad, plant.mass, plant.damping
    rig[k.R_T_MIN], rig[k.R_T_MAX], rig[k.R_RUNAWAY] = p["T_min"], p["T_max"], sim.desc.tension_runaway_factor
    rig[k.R_STIFFNESS], rig[k.R_CABLE_DAMPING], rig[k.R_FRICTION] = plant.k, plant.c, plant.friction
    rig[k.R_GRAVITY] = GRAVITY_M_S2
    rig[k.R_NOMINAL_MU], rig[k.R_NOMINAL_V_SAT] = sim.nominal_routing.mu, sim.nominal_routing.v_sat_m_s
    rig[k.R_PAID_OUT] = float(sim.nominal_routing.paid_out)
    rig[k.R_TRUE_MU], rig[k.R_TRUE_V_SAT] = plant.routing.mu, plant.routing.v_sat_m_s
    rig[k.R_NOMINAL_LEAD], rig[k.R_NOMINAL_MASS] = nominal_act.lead_m_per_rad, nominal_act.reflected_mass_kg
    rig[k.R_NOMINAL_DAMPING] = nominal_act.slider_damping
    return rig


def _path(sim: CdsmSimulation) -> np.ndarray:
    """The charging path's numbers for `ChargingPath.distance_m`."""
    path = sim.path
    p0, p1, direction = path._ends
    out = np.zeros(k.PATH_SIZE)
    out[k.P_CENTRE_X], out[k.P_CENTRE_Y] = path.centre_m
    out[k.P_RADIUS], out[k.P_ANGLE], out[k.P_PHI1] = path.radius_m, path.central_angle_rad, path.phi1_rad
    out[k.P_LINE] = path.line_length_m
    out[k.P_P0X], out[k.P_P0Y], out[k.P_P1X], out[k.P_P1Y] = p0[0], p0[1], p1[0], p1[1]
    out[k.P_DIRX], out[k.P_DIRY] = direction
    return out
