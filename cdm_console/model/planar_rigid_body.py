"""Rigid-body dynamics of a planar serial arm, identified from Pinocchio and evaluated compiled.

A planar chain of revolute joints on parallel axes has inverse dynamics linear in its parameters,
per link k (m_k, m_k a_k, m_k b_k, I_k + m_k (a_k^2 + b_k^2)) with (a_k, b_k) the CoM seen from the
link's distal point (a along the link, b across it) and I_k the inertia about the CoM, then a
viscous friction F: `planar_regressor` Phi(q, qd, qd_r, qdd_r) pi = M qdd_r + C(q, qd) qd_r + g + F qd_r,
with the C that makes M_dot - 2C skew-symmetric (C = sum_k m_k Jc_k^T Jc_k_dot over the link CoMs).
In the arm's plane a positive joint angle turns the link's x towards the plane's y, and gravity
(`gravity_m_s2`, positive) points along -y.

M(q) is also written out directly (`mass_matrix`, one pass over the links) for the plants.

`identify` samples Pinocchio's rnea at random states of a model built from a URDF, solves for pi
by least squares, and checks on other states that the mass matrix and the forward dynamics it
gives reproduce Pinocchio's crba and aba to 1e-10 relative; the compiled plants then evaluate
M(q), C(q, v) v + g(q) and the forward dynamics with it. Nothing is typed in by hand: change the
URDF and pi follows, and a model the planar regressor cannot express is refused.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from cdm_console.jit import njit
from cdm_console.sim.small_linalg import cholesky_solve, matvec

if TYPE_CHECKING:
    import pinocchio as pin

SAMPLES = 40
"""States sampled for the fit (n equations each, 4n unknowns) and as many others for the check."""
RELATIVE_TOLERANCE = 1e-10


class IdentificationError(ValueError):
    """Pinocchio's dynamics of this model are not those of a planar chain."""


@njit(cache=True, aot=("f8[:,::1](f8[:], f8, f8[:], f8[:], f8[:], f8[:])",))
def planar_regressor(lengths_m, gravity_m_s2, q, qd, qd_r, qdd_r):  # pragma: no cover - compiled
    """(n, 4n + 1) Phi such that Phi @ pi = M qdd_r + C(q, qd) qd_r + g + F qd_r (n = len(q) joints)."""
    dof = q.shape[0]
    phi = np.zeros((dof, 4 * dof + 1))
    e = np.empty((dof, 2))
    n = np.empty((dof, 2))
    ds = np.empty(dof)
    dsr = np.empty(dof)
    ddsr = np.empty(dof)
    s = w = wr = ar = 0.0
    for j in range(dof):
        s += q[j]
        w += qd[j]
        wr += qd_r[j]
        ar += qdd_r[j]
        e[j, 0], e[j, 1] = math.cos(s), math.sin(s)
        n[j, 0], n[j, 1] = -math.sin(s), math.cos(s)
        ds[j], dsr[j], ddsr[j] = w, wr, ar
    ax = ay = 0.0  # reference acceleration of the distal point P_k: J_P qdd_r + J_P_dot qd_r
    for k in range(dof):
        lk = lengths_m[k]
        ex, ey, nx, ny = e[k, 0], e[k, 1], n[k, 0], n[k, 1]
        ax += lk * (nx * ddsr[k] - ex * ds[k] * dsr[k])
        ay += lk * (ny * ddsr[k] - ey * ds[k] * dsr[k])
        # v_a, v_b: reference accelerations multiplying m*a and m*b
        vax = nx * ddsr[k] - ds[k] * ex * dsr[k]
        vay = ny * ddsr[k] - ds[k] * ey * dsr[k]
        vbx = -ex * ddsr[k] - ds[k] * nx * dsr[k]
        vby = -ey * ddsr[k] - ds[k] * ny * dsr[k]
        col = 4 * k
        u_a = nx * ax + ny * ay + gravity_m_s2 * ny
        u_b = -(ex * ax + ey * ay) - gravity_m_s2 * ey
        for i in range(k + 1):
            # column i of J_P for point P_k: sum_{j=i..k} L_j n_j
            jx = jy = 0.0
            for j in range(i, k + 1):
                jx += lengths_m[j] * n[j, 0]
                jy += lengths_m[j] * n[j, 1]
            phi[i, col] = jx * ax + jy * ay + gravity_m_s2 * jy
            phi[i, col + 1] = jx * vax + jy * vay + u_a
            phi[i, col + 2] = jx * vbx + jy * vby + u_b
            phi[i, col + 3] = ddsr[k]
    for i in range(dof):
        phi[i, 4 * dof] = qd_r[i]
    return phi


def identify(model: pin.Model, lengths_m: np.ndarray, gravity_m_s2: float) -> np.ndarray:
    """pi (4n + 1 entries, friction 0) with Phi(q, v, v, a) pi = rnea(q, v, a), checked against crba and aba.

    `lengths_m`: the distance from each joint to the next (the last to any point of the last link);
    `gravity_m_s2`: g along the plane's -y (negative when the plane's y is the world's down).
    """
    import pinocchio as pin  # the caller built `model` with it; the kernels here need no Pinocchio

    data, dof = model.createData(), model.nv
    rng = np.random.default_rng(0)
    rows, torques = [], []
    for _ in range(SAMPLES):
        q, v, a = rng.uniform(-1.0, 1.0, size=(3, dof)) * np.array([np.pi, 3.0, 10.0])[:, None]
        rows.append(planar_regressor(lengths_m, gravity_m_s2, q, v, v, a)[:, : 4 * dof])
        torques.append(pin.rnea(model, data, q, v, a))
    fit = np.linalg.lstsq(np.vstack(rows), np.concatenate(torques), rcond=None)[0]
    pi = np.append(fit, 0.0)
    for _ in range(SAMPLES):
        q, v, tau = rng.uniform(-1.0, 1.0, size=(3, dof)) * np.array([np.pi, 3.0, 50.0])[:, None]
        _compare(mass_matrix(lengths_m, gravity_m_s2, pi, q), _symmetric(pin.crba(model, data, q)), "mass matrix", q)
        _compare(forward_dynamics(lengths_m, gravity_m_s2, pi, q, v, tau), pin.aba(model, data, q, v, tau),
                 "forward dynamics", q)
    return pi


def _symmetric(upper: np.ndarray) -> np.ndarray:
    return np.triu(upper) + np.triu(upper, 1).T


def _compare(identified: np.ndarray, live: np.ndarray, what: str, q: np.ndarray) -> None:
    error = float(np.max(np.abs(identified - live)))
    if not error <= RELATIVE_TOLERANCE * max(1.0, float(np.max(np.abs(live)))):
        raise IdentificationError(f"{what} identified from Pinocchio misses its live value by {error:.2e} at "
                                  f"q = {np.round(q, 3).tolist()}: the model is not a planar chain")


@njit(cache=True, aot=("f8[:,::1](f8[:], f8, f8[:], f8[:])",))
def mass_matrix(lengths_m, gravity_m_s2, pi, q):  # pragma: no cover - compiled
    """M(q) from pi directly: M_ij = sum over links k >= max(i, j) of m_k (c_k - O_i).(c_k - O_j) + I_k.

    With r_ik = P_k - O_i (P_k the distal point of link k, O_i joint i) and c_k = P_k + a e_k + b n_k,
    each term is pi_1 r_ik.r_jk + pi_2 e_k.(r_ik + r_jk) + pi_3 n_k.(r_ik + r_jk) + pi_4.
    """
    dof = q.shape[0]
    joints = np.zeros((dof + 1, 2))  # O_0 .. O_(n-1), then P_(n-1): joint k+1 is P_k
    axes = np.empty((dof, 2))
    s = 0.0
    for k in range(dof):
        s += q[k]
        axes[k, 0], axes[k, 1] = math.cos(s), math.sin(s)
        joints[k + 1, 0] = joints[k, 0] + lengths_m[k] * axes[k, 0]
        joints[k + 1, 1] = joints[k, 1] + lengths_m[k] * axes[k, 1]
    mass = np.zeros((dof, dof))
    for k in range(dof):
        ex, ey = axes[k, 0], axes[k, 1]
        nx, ny = -ey, ex
        px, py = joints[k + 1, 0], joints[k + 1, 1]
        m, ma, mb, inertia = pi[4 * k], pi[4 * k + 1], pi[4 * k + 2], pi[4 * k + 3]
        for i in range(k + 1):
            rix, riy = px - joints[i, 0], py - joints[i, 1]
            for j in range(i, k + 1):
                rjx, rjy = px - joints[j, 0], py - joints[j, 1]
                sx, sy = rix + rjx, riy + rjy
                mass[i, j] += (m * (rix * rjx + riy * rjy) + ma * (ex * sx + ey * sy) + mb * (nx * sx + ny * sy)
                               + inertia)
    for i in range(dof):
        for j in range(i):
            mass[i, j] = mass[j, i]
    return mass


@njit(cache=True)
def nonlinear_effects(lengths_m, gravity_m_s2, pi, q, v):  # pragma: no cover - compiled
    """C(q, v) v + g(q) + F v."""
    zero = np.zeros(q.shape[0])
    return matvec(planar_regressor(lengths_m, gravity_m_s2, q, v, v, zero), pi)


@njit(cache=True, aot=("f8[::1](f8[:], f8, f8[:], f8[:], f8[:], f8[:])",))
def forward_dynamics(lengths_m, gravity_m_s2, pi, q, v, tau):  # pragma: no cover - compiled
    """a with M(q) a + C(q, v) v + g(q) + F v = tau (M is symmetric positive definite)."""
    acc = tau - nonlinear_effects(lengths_m, gravity_m_s2, pi, q, v)
    cholesky_solve(mass_matrix(lengths_m, gravity_m_s2, pi, q), acc)
    return acc
