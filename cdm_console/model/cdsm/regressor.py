"""The paper's dynamic parameter vector pi (A5) and the Slotine-Li regressor Phi (A6) of the planar arm.

pi holds, per link k, (m_k, m_k a_k, m_k b_k, I_k + m_k (a_k^2 + b_k^2)) and finally the joint
viscous friction F, where (a_k, b_k) is the CoM seen from the link's distal frame O_k, a along the
link (the paper's z) and b across it (the paper's x), and I_k the inertia about the CoM.
Phi(q, qd, qd_r, qdd_r) pi = M(q) qdd_r + C(q, qd) qd_r + g(q) + F qd_r, with the C that makes
M_dot - 2C skew-symmetric (Property 3): C = sum_k m_k Jc_k^T Jc_k_dot over the link CoMs.
The appendix's closed-form entries are garbled in the text, so Phi is derived here from the same
parameterisation and checked against Pinocchio's rnea (tests). The controllers use it with their
estimate of pi; the plant uses it with the pi identified from Pinocchio's rnea at build time and
checked against its aba. Both evaluate it at every step, compiled; the law itself, for a planar
chain of any length, is model/planar_rigid_body.py's.
"""

from __future__ import annotations

import numpy as np

from cdm_console.jit import njit
from cdm_console.model.planar_rigid_body import planar_regressor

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


@njit(cache=True, aot=("f8[:,::1](UniTuple(f8, 3), f8[:], f8[:], f8[:], f8[:])",
                       "f8[:,::1](f8[:], f8[:], f8[:], f8[:], f8[:])"))
def regressor(lengths_m, q, qd, qd_r, qdd_r):  # pragma: no cover - compiled
    """(3, 13) Phi such that Phi @ pi = M qdd_r + C(q, qd) qd_r + g + F qd_r (model/planar_rigid_body.py)."""
    return planar_regressor(lengths_m, GRAVITY_M_S2, q, qd, qd_r, qdd_r)
