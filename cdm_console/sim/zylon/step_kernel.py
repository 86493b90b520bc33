"""The arithmetic of one `ClosedLoopIntegrator` step, compiled; Pinocchio's M and C q̇ + g stay live.

A step is `predict` (the eliminated linear part and the midpoint), Pinocchio's crba and
nonLinearEffects at that midpoint (called from Python), then `correct` (the 6×6 momentum solve by
Cholesky and the state update). Splitting around Pinocchio keeps the rigid-body terms live while
the dozen small numpy operations per step become two compiled calls.
"""

from __future__ import annotations

import math

import numpy as np

from cdm_console.jit import njit
from cdm_console.sim.matvec import matvec


@njit(cache=True)
def predict(a: np.ndarray, b: np.ndarray, state: np.ndarray, out: np.ndarray, v_mid: np.ndarray, accel: np.ndarray,
            h: float) -> None:
    """out = A X + b (eliminated σ increments, linear momentum part, midpoint q); v_mid = q̇ + h q̈ / 2."""
    size = state.shape[0]
    for i in range(size):
        total = b[i]
        for j in range(size):
            total += a[i, j] * state[j]
        out[i] = total
    n = accel.shape[0]
    for i in range(n):
        v_mid[i] = state[3 * n + i] + 0.5 * h * accel[i]


@njit(cache=True)
def correct(mass: np.ndarray, shift: np.ndarray, effects: np.ndarray, external: np.ndarray, out: np.ndarray,
            update: np.ndarray, state: np.ndarray, accel: np.ndarray, h: float) -> bool:
    """Solve (M + shift) Δq̇ = rhs, apply ΔX = U (s1, s2, q̇, Δq̇) and set q̈ = Δq̇ / h; False when the
    shifted mass matrix is not positive definite (nothing changed, the caller solves another way)."""
    n = accel.shape[0]
    lower = mass + shift
    rhs = np.empty(n)
    for i in range(n):
        rhs[i] = out[2 * n + i] - h * (effects[i] - external[i])
    for j in range(n):  # Cholesky, M = L L^T, in place in the lower triangle
        diagonal = lower[j, j]
        for k in range(j):
            diagonal -= lower[j, k] * lower[j, k]
        if diagonal <= 0.0:
            return False
        lower[j, j] = math.sqrt(diagonal)
        for i in range(j + 1, n):
            value = lower[i, j]
            for k in range(j):
                value -= lower[i, k] * lower[j, k]
            lower[i, j] = value / lower[j, j]
    dv = rhs
    for i in range(n):
        for k in range(i):
            dv[i] -= lower[i, k] * dv[k]
        dv[i] /= lower[i, i]
    for i in range(n - 1, -1, -1):
        for k in range(i + 1, n):
            dv[i] -= lower[k, i] * dv[k]
        dv[i] /= lower[i, i]
    apply_update(out, dv, update, state, accel, h)
    return True


@njit(cache=True)
def apply_update(out: np.ndarray, dv: np.ndarray, update: np.ndarray, state: np.ndarray, accel: np.ndarray,
                 h: float) -> None:
    """state += U (s1, s2, q̇, Δq̇) and q̈ = Δq̇ / h, given the solved Δq̇."""
    n = accel.shape[0]
    y = np.empty(4 * n)
    y[: 2 * n] = out[: 2 * n]
    y[2 * n : 3 * n] = state[3 * n :]
    y[3 * n :] = dv
    step = matvec(update, y)
    for i in range(4 * n):
        state[i] += step[i]
    for i in range(n):
        accel[i] = dv[i] / h
