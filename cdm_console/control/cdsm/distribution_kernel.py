"""The tension distribution compiled (numba), see distribution.py: the active-set enumeration it calls, and
`solve_distribution`, the whole of `TensionDistributor.solve` for the compiled CDSM tick (numpy_blas.py makes
its SVD and products numpy's own, to the last bit)."""

from __future__ import annotations

import numpy as np

from cdm_console.control.cdsm.numpy_blas import gram, matvec, matvec_transposed, solve, svd
from cdm_console.jit import njit, register_jitable

MULTIPLIER_TOL = 1e-9
FEASIBILITY_TOL = 1e-7
"""KKT tolerances: a multiplier below -MULTIPLIER_TOL is negative; a face is violated beyond FEASIBILITY_TOL."""
_TIE_REL = 1e-9
"""Two candidates whose measures differ by less than this (relative) tie: the next measure decides.
Exact ties are common when no lambda can relieve the worst cable (every candidate then has the
same largest violation); without this, round-off (which differs between BLAS kernels and CPUs)
picked among them and tension set-points hundreds of newtons apart."""


@njit(cache=True)
def _det3(a, b, c, d, e, f, g, h, i):  # pragma: no cover - compiled
    """The determinant of the rows (a, b, c), (d, e, f), (g, h, i), expanded along the first row."""
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)


@njit(cache=True)
def _solve_small(g, r, size, nu):  # pragma: no cover - compiled
    """Solve the size x size system g nu = r (size <= 3) by Cramer's rule into `nu`; whether it is regular."""
    if size == 1:
        if abs(g[0, 0]) < 1e-12:
            return False
        nu[0] = r[0] / g[0, 0]
        return True
    if size == 2:
        det = g[0, 0] * g[1, 1] - g[0, 1] * g[1, 0]
        if abs(det) < 1e-12:
            return False
        nu[0] = (r[0] * g[1, 1] - g[0, 1] * r[1]) / det
        nu[1] = (g[0, 0] * r[1] - r[0] * g[1, 0]) / det
        return True
    det = _det3(g[0, 0], g[0, 1], g[0, 2], g[1, 0], g[1, 1], g[1, 2], g[2, 0], g[2, 1], g[2, 2])
    if abs(det) < 1e-12:
        return False
    nu[0] = _det3(r[0], g[0, 1], g[0, 2], r[1], g[1, 1], g[1, 2], r[2], g[2, 1], g[2, 2]) / det
    nu[1] = _det3(g[0, 0], r[0], g[0, 2], g[1, 0], r[1], g[1, 2], g[2, 0], r[2], g[2, 2]) / det
    nu[2] = _det3(g[0, 0], g[0, 1], r[0], g[1, 0], g[1, 1], r[1], g[2, 0], g[2, 1], r[2]) / det
    return True


@njit(cache=True)
def _less_than(x, y):  # pragma: no cover - compiled
    """-1, 0 or 1: x clearly below y, tied with y (within _TIE_REL), clearly above."""
    if abs(x - y) <= _TIE_REL * max(1.0, abs(x), abs(y)):
        return 0
    return -1 if x < y else 1


@njit(cache=True)
def _less_violating(violation, squares, norm, best_violation, best_squares, best_norm):  # pragma: no cover
    """Whether a candidate ranks before the best so far: (largest violation, sum of squares, norm)."""
    for x, y in ((violation, best_violation), (squares, best_squares), (norm, best_norm)):
        order = _less_than(x, y)
        if order != 0:
            return order < 0
    return False


@njit(cache=True, aot=("Tuple((f8[::1], i8, b1))(f8[:,:], f8[:], i8[:,:], i8[:])",))
def enumerate_active_sets(a, b, sets, sizes):  # pragma: no cover - compiled
    """Least-norm lambda with a @ lambda <= b over candidate active sets (rows of `sets`, -1 padded).

    Returns (lambda, index of the winning set or -1 for the empty set, feasible). When no candidate
    is feasible the least-violating one is returned with feasible = False: the smallest largest
    violation, ties broken by the smallest sum of squared violations, then by the smallest norm.
    """
    dim = a.shape[1]
    best = np.zeros(dim)
    best_norm = np.inf
    best_set = -2
    fallback = np.zeros(dim)
    fallback_set = -1
    fallback_violation = np.inf
    fallback_squares = np.inf
    fallback_norm = np.inf
    g = np.zeros((3, 3))
    r = np.zeros(3)
    nu = np.zeros(3)
    lam = np.zeros(dim)  # one buffer for every candidate (no allocation in the loop)
    for idx in range(-1, sets.shape[0]):
        size = 0 if idx < 0 else sizes[idx]
        lam[:] = 0.0
        if size > 0:
            for i in range(size):
                r[i] = -b[sets[idx, i]]
                for j in range(size):
                    acc = 0.0
                    for d in range(dim):
                        acc += a[sets[idx, i], d] * a[sets[idx, j], d]
                    g[i, j] = acc
            if not _solve_small(g, r, size, nu):
                continue
            negative = False
            for i in range(size):
                if nu[i] < -MULTIPLIER_TOL:
                    negative = True
            if negative:
                continue
            for i in range(size):
                for d in range(dim):
                    lam[d] -= a[sets[idx, i], d] * nu[i]
        violation = 0.0
        squares = 0.0
        for f in range(a.shape[0]):
            slack = -b[f]
            for d in range(dim):
                slack += a[f, d] * lam[d]
            if slack > 0.0:
                squares += slack * slack
                violation = max(violation, slack)
        norm = 0.0
        for d in range(dim):
            norm += lam[d] * lam[d]
        if violation <= FEASIBILITY_TOL:
            if norm < best_norm:
                best_norm, best_set = norm, idx
                best[:] = lam
        elif _less_violating(violation, squares, norm, fallback_violation, fallback_squares, fallback_norm):
            fallback_violation, fallback_squares, fallback_norm, fallback_set = violation, squares, norm, idx
            fallback[:] = lam
    if best_set > -2:
        return best, best_set, True
    return fallback, fallback_set, False


@register_jitable
def clip(value, low, high):  # pragma: no cover - compiled
    """np.clip of one value (NaN stays NaN)."""
    if value != value:
        return value
    return min(max(value, low), high)


@register_jitable
def _kkt_point(fns, a, b, active):  # pragma: no cover - compiled
    """`TensionDistributor._kkt_point` with the faces `active` tight (none: lambda = 0); (lambda, ok)."""
    dim = a.shape[1]
    lam = np.zeros(dim)
    if active.shape[0] > 0:
        a_s = np.empty((active.shape[0], dim))
        rhs = np.empty(active.shape[0])
        for i in range(active.shape[0]):
            a_s[i] = a[active[i]]
            rhs[i] = -b[active[i]]
        g = np.empty((active.shape[0], active.shape[0]))
        gram(fns, a_s, g)
        nu, ok = solve(fns, g, rhs)
        if not ok:
            return lam, False
        for i in range(nu.shape[0]):
            if nu[i] < -MULTIPLIER_TOL:
                return lam, False
        matvec_transposed(fns, -a_s, nu, lam)
    slack = np.empty(a.shape[0])
    matvec(fns, a, lam, slack)
    for f in range(a.shape[0]):
        if not slack[f] - b[f] <= FEASIBILITY_TOL:
            return lam, False
    return lam, True


@register_jitable
def solve_distribution(fns, lwork, jac, wrench, t_min, t_max, sets, sizes, last, tensions):  # pragma: no cover
    """`TensionDistributor.solve` on numpy's own LAPACK and BLAS (numpy_blas.py), bit for bit.

    Writes the tensions into `tensions`; returns (feasible, the new last active set, ok), ok False
    where numpy's SVD would raise (the caller then runs the Python distribution).
    """
    n, m = jac.shape
    u, s, vt, ok = svd(fns, jac, lwork)
    if not ok:
        return False, last, False
    scaled = np.empty(n)
    matvec_transposed(fns, u, wrench, scaled)
    scaled = scaled / s
    pinv_part = np.empty(m)
    matvec_transposed(fns, vt[:n], scaled, pinv_part)
    dim = m - n
    a = np.empty((2 * m, dim))
    b = np.empty(2 * m)
    for i in range(m):
        for d in range(dim):
            a[i, d] = -vt[n + d, i]
            a[m + i, d] = vt[n + d, i]
        b[i] = pinv_part[i] - t_min
        b[m + i] = t_max - pinv_part[i]
    active = sets[last, : sizes[last]] if last >= 0 else sets[0, :0]
    lam, feasible = _kkt_point(fns, a, b, active)
    if not feasible:
        lam, last, feasible = enumerate_active_sets(a, b, sets, sizes)
    spread = np.empty(m)
    matvec_transposed(fns, vt[n:], lam, spread)
    for i in range(m):
        tensions[i] = clip(pinv_part[i] + spread[i], t_min, t_max)
    return feasible, last, True
