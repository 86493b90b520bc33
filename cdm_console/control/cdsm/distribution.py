"""Tension distribution tau0 = J_hat^+ mu + N lambda (eq. 17) with every tension in [T_min, T_max].

Among all lambda that keep the tensions within bounds we take the one of least norm: because N is
an orthonormal basis of ker(J_hat) and J_hat^+ mu is orthogonal to it, that is the least-norm
(least-energy) tension vector that produces mu. It is the projection of lambda = 0 onto a polytope
in R^(m-n); with n = 3 joints and m = 6 cables it has 12 faces and at most 3 are active at the
optimum, so every candidate active set is solved at once and the best KKT point is kept (exact,
no iteration). If no lambda satisfies the bounds the least-violating candidate (smallest largest
violation, then smallest sum of squared violations, then least norm) is clipped and
`feasible` is False.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

from cdm_console.control.cdsm.distribution_kernel import FEASIBILITY_TOL, MULTIPLIER_TOL, enumerate_active_sets


@dataclass(frozen=True)
class Distribution:
    """One solution of eq. (17)."""

    tensions: np.ndarray
    null_weights: np.ndarray
    """lambda of eq. (17)."""
    feasible: bool


def null_space(jac: np.ndarray) -> np.ndarray:
    """(m, m - n) orthonormal basis N of ker(J), from the SVD (J assumed full rank)."""
    _, _, vt = np.linalg.svd(jac)
    return vt[jac.shape[0]:].T


class TensionDistributor:
    """Solve eq. (17) for a 3 x m Jacobian with box bounds on the tensions.

    The active set of the last solution is tried first (it rarely changes from one control tick
    to the next); only when it fails the KKT test are all candidate sets solved (compiled).
    """

    def __init__(self, n_cables: int = 6, n_joints: int = 3) -> None:
        dim = n_cables - n_joints
        faces = range(2 * n_cables)
        combos = [c for size in range(1, dim + 1) for c in combinations(faces, size)]
        self._sets = np.full((len(combos), dim), -1, dtype=np.int64)
        for i, c in enumerate(combos):
            self._sets[i, : len(c)] = c
        self._sizes = np.array([len(c) for c in combos], dtype=np.int64)
        self._last = -1

    def solve(self, jac: np.ndarray, wrench: np.ndarray, t_min: float, t_max: float) -> Distribution:
        """Least-norm tensions with J tau0 = wrench and t_min <= tau0 <= t_max."""
        u, s, vt = np.linalg.svd(jac)
        n = jac.shape[0]
        pinv_part = vt[:n].T @ ((u.T @ wrench) / s)
        basis = vt[n:].T
        # faces: A lambda <= b, i.e. -N lambda <= p - t_min and N lambda <= t_max - p
        a = np.ascontiguousarray(np.vstack([-basis, basis]))
        b = np.concatenate([pinv_part - t_min, t_max - pinv_part])
        lam = self._kkt_point(a, b)
        feasible = True
        if lam is None:
            lam, self._last, feasible = enumerate_active_sets(a, b, self._sets, self._sizes)
        tensions = np.clip(pinv_part + basis @ lam, t_min, t_max)
        return Distribution(tensions, lam, feasible)

    def _kkt_point(self, a: np.ndarray, b: np.ndarray) -> np.ndarray | None:
        """lambda with the last solution's faces tight, if it satisfies all KKT conditions."""
        if self._last < 0:
            lam = np.zeros(a.shape[1])
        else:
            active = self._sets[self._last, : self._sizes[self._last]]
            a_s = a[active]
            try:
                nu = np.linalg.solve(a_s @ a_s.T, -b[active])
            except np.linalg.LinAlgError:
                return None
            if (nu < -MULTIPLIER_TOL).any():
                return None
            lam = -a_s.T @ nu
        return lam if (a @ lam - b <= FEASIBILITY_TOL).all() else None
