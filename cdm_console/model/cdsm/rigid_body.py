"""The arm's rigid-body dynamics identified from Pinocchio when the plant is built, for the compiled plant.

The planar arm's inverse dynamics are linear in its parameters: rnea(q, v, a) = Phi(q, v, v, a) pi_rb
with the regressor Phi of regressor.py (friction column left out). `identify` samples Pinocchio's
rnea at random states of the model built from the URDF, solves for pi_rb by least squares, and
checks on other states that the mass matrix and the forward dynamics it gives reproduce Pinocchio's
crba and aba to 1e-10 relative; the compiled plant (sim/cdsm/plant_kernel.py) then solves
M(q) a = tau - n(q, v) with them. Nothing is typed in by hand: change the URDF and pi_rb follows,
and a URDF whose dynamics the regressor cannot express is refused.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from cdm_console.jit import njit
from cdm_console.model.cdsm.regressor import N_PARAMS, regressor
from cdm_console.sim.matvec import matvec

SAMPLES = 40
"""States sampled for the fit (3 equations each, 12 unknowns) and as many others for the check."""
RELATIVE_TOLERANCE = 1e-10


class IdentificationError(ValueError):
    """Pinocchio's dynamics of this model are not those of the planar regressor."""


def identify(model: pin.Model, lengths_m: np.ndarray) -> np.ndarray:
    """pi_rb (13 entries, friction 0) with Phi(q, v, v, a) pi_rb = rnea(q, v, a), checked against aba."""
    data = model.createData()
    rng = np.random.default_rng(0)
    rows, torques = [], []
    for _ in range(SAMPLES):
        q, v, a = rng.uniform(-1.0, 1.0, size=(3, 3)) * (np.pi, 3.0, 10.0)
        rows.append(regressor(lengths_m, q, v, v, a)[:, : N_PARAMS - 1])
        torques.append(pin.rnea(model, data, q, v, a))
    fit = np.linalg.lstsq(np.vstack(rows), np.concatenate(torques), rcond=None)[0]
    pi_rb = np.append(fit, 0.0)
    for _ in range(SAMPLES):
        q, v, tau = rng.uniform(-1.0, 1.0, size=(3, 3)) * (np.pi, 3.0, 50.0)
        _compare(mass_matrix(lengths_m, pi_rb, q), _symmetric(pin.crba(model, data, q)), "mass matrix", q)
        _compare(forward_dynamics(lengths_m, pi_rb, q, v, tau), pin.aba(model, data, q, v, tau),
                 "forward dynamics", q)
    return pi_rb


def _symmetric(upper: np.ndarray) -> np.ndarray:
    return np.triu(upper) + np.triu(upper, 1).T


def _compare(identified: np.ndarray, live: np.ndarray, what: str, q: np.ndarray) -> None:
    error = float(np.max(np.abs(identified - live)))
    if error > RELATIVE_TOLERANCE * max(1.0, float(np.max(np.abs(live)))):
        raise IdentificationError(f"{what} identified from Pinocchio misses its live value by {error:.2e} at "
                                  f"q = {np.round(q, 3).tolist()}: the URDF is not a planar 3-link arm")


@njit(cache=True)
def mass_matrix(lengths_m, pi_rb, q):  # pragma: no cover - compiled
    """M(q): column i is Phi(q, 0, 0, e_i) pi_rb less the gravity Phi(q, 0, 0, 0) pi_rb."""
    zero = np.zeros(3)
    gravity = matvec(regressor(lengths_m, q, zero, zero, zero), pi_rb)
    mass = np.empty((3, 3))
    for i in range(3):
        unit = np.zeros(3)
        unit[i] = 1.0
        mass[:, i] = matvec(regressor(lengths_m, q, zero, zero, unit), pi_rb) - gravity
    return mass


@njit(cache=True)
def forward_dynamics(lengths_m, pi_rb, q, v, tau):  # pragma: no cover - compiled
    """a with M(q) a + C(q, v) v + g(q) = tau, by Cholesky (M is symmetric positive definite)."""
    zero = np.zeros(3)
    rhs = tau - matvec(regressor(lengths_m, q, v, v, zero), pi_rb)
    m = mass_matrix(lengths_m, pi_rb, q)
    n = 3
    low = np.zeros((n, n))
    for j in range(n):
        s = m[j, j]
        for k in range(j):
            s -= low[j, k] * low[j, k]
        low[j, j] = np.sqrt(s)
        for i in range(j + 1, n):
            s = m[i, j]
            for k in range(j):
                s -= low[i, k] * low[j, k]
            low[i, j] = s / low[j, j]
    y = np.empty(n)
    for i in range(n):
        s = rhs[i]
        for k in range(i):
            s -= low[i, k] * y[k]
        y[i] = s / low[i, i]
    acc = np.empty(n)
    for i in range(n - 1, -1, -1):
        s = y[i]
        for k in range(i + 1, n):
            s -= low[k, i] * acc[k]
        acc[i] = s / low[i, i]
    return acc
