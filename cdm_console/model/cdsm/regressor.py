"""The paper's dynamic parameter vector pi (A5) and the Slotine-Li regressor Phi (A6) of the planar arm.

pi holds, per link k, (m_k, m_k a_k, m_k b_k, I_k + m_k (a_k^2 + b_k^2)) and finally the joint
viscous friction F, where (a_k, b_k) is the CoM seen from the link's distal frame O_k, a along the
link (the paper's z) and b across it (the paper's x), and I_k the inertia about the CoM.
Phi(q, qd, qd_r, qdd_r) pi = M(q) qdd_r + C(q, qd) qd_r + g(q) + F qd_r, with the C that makes
M_dot - 2C skew-symmetric (Property 3): C = sum_k m_k Jc_k^T Jc_k_dot over the link CoMs.
The appendix's closed-form entries are garbled in the text, so Phi is derived here from the same
parameterisation and checked against Pinocchio's rnea (tests). The controllers use it with their
estimate of pi; the plant uses it with the pi identified from Pinocchio's rnea at build time and
checked against its aba (rigid_body.py). Compiled with numba: both evaluate it at every step.
"""

from __future__ import annotations

import math

import numpy as np

from cdm_console.jit import njit

GRAVITY_M_S2 = 9.81
N_PARAMS = 13


def paper_parameters(masses: np.ndarray, com_distal_m: np.ndarray, inertia_zz: np.ndarray,
                     friction: float) -> np.ndarray:
    """pi of (A5) from link masses, CoMs (a, b) relative to O_k, inertias about the CoM and F."""
    pi = np.empty(N_PARAMS)
    for k in range(3):
        a, b = com_distal_m[k]
        m = masses[k]
        pi[4 * k : 4 * k + 4] = (m, m * a, m * b, inertia_zz[k] + m * (a * a + b * b))
    pi[12] = friction
    return pi


@njit(cache=True)
def regressor(lengths_m, q, qd, qd_r, qdd_r):  # pragma: no cover - compiled
    """(3, 13) Phi such that Phi @ pi = M qdd_r + C(q, qd) qd_r + g + F qd_r."""
    phi = np.zeros((3, N_PARAMS))
    e = np.empty((3, 2))
    n = np.empty((3, 2))
    ds = np.empty(3)
    dsr = np.empty(3)
    ddsr = np.empty(3)
    s = w = wr = ar = 0.0
    for j in range(3):
        s += q[j]
        w += qd[j]
        wr += qd_r[j]
        ar += qdd_r[j]
        e[j, 0], e[j, 1] = math.cos(s), math.sin(s)
        n[j, 0], n[j, 1] = -math.sin(s), math.cos(s)
        ds[j], dsr[j], ddsr[j] = w, wr, ar
    ax = ay = 0.0  # reference acceleration of the distal point P_k: J_P qdd_r + J_P_dot qd_r
    for k in range(3):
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
        u_a = nx * ax + ny * ay + GRAVITY_M_S2 * ny
        u_b = -(ex * ax + ey * ay) - GRAVITY_M_S2 * ey
        for i in range(k + 1):
            # column i of J_P for point P_k: sum_{j=i..k} L_j n_j
            jx = jy = 0.0
            for j in range(i, k + 1):
                jx += lengths_m[j] * n[j, 0]
                jy += lengths_m[j] * n[j, 1]
            phi[i, col] = jx * ax + jy * ay + GRAVITY_M_S2 * jy
            phi[i, col + 1] = jx * vax + jy * vay + u_a
            phi[i, col + 2] = jx * vbx + jy * vby + u_b
            phi[i, col + 3] = ddsr[k]
    for i in range(3):
        phi[i, 12] = qd_r[i]
    return phi
