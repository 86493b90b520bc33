"""The `ClosedLoopIntegrator` steps, compiled: many steps in one call.

A step is `predict` (the eliminated linear part and the midpoint), M and C q̇ + g at that midpoint
from the rigid-body parameters identified from Pinocchio when the arm was built (checked there
against its crba and aba, model/planar_rigid_body.py), then `correct` (the 6×6 momentum solve by
Cholesky and the state update). `advance` runs them for many steps and stops early, leaving the
step's prediction in place, when the shifted mass matrix is not positive definite.
"""

from __future__ import annotations

import numpy as np

from cdm_console.jit import njit
from cdm_console.model.planar_rigid_body import mass_matrix, nonlinear_effects
from cdm_console.sim.small_linalg import cholesky_solve, matvec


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
    if not cholesky_solve(lower, rhs):
        return False
    apply_update(out, rhs, update, state, accel, h)
    return True


@njit(cache=True, aot=("none(f8[:], f8[:], f8[:,:], f8[:], f8[:], f8)",))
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


@njit(cache=True, aot=("i8(f8[:,:], f8[:], f8[:], f8[:], f8[:], f8[:], f8[:,:], f8[:], f8[:,:], f8, f8[:], f8, f8[:], "
                       "i8)",))
def advance(a: np.ndarray, b: np.ndarray, state: np.ndarray, out: np.ndarray, v_mid: np.ndarray, accel: np.ndarray,
            shift: np.ndarray, external: np.ndarray, update: np.ndarray, h: float, lengths: np.ndarray,
            gravity: float, pi: np.ndarray, steps: int) -> int:
    """Up to `steps` steps in place; the number done (fewer when `correct` refused one: its
    prediction is left in out and v_mid, M and C q̇ + g are `midpoint_terms` of it)."""
    for done in range(steps):
        predict(a, b, state, out, v_mid, accel, h)
        mass, effects = midpoint_terms(out, v_mid, lengths, gravity, pi)
        if not correct(mass, shift, effects, external, out, update, state, accel, h):
            return done
    return steps


@njit(cache=True, aot=("Tuple((f8[:,::1], f8[::1]))(f8[:], f8[:], f8[:], f8, f8[:])",))
def midpoint_terms(out: np.ndarray, v_mid: np.ndarray, lengths: np.ndarray, gravity: float,
                   pi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """M and C q̇ + g at the predicted midpoint (q_mid is the last block of out)."""
    q_mid = out[3 * v_mid.shape[0]:].copy()
    return mass_matrix(lengths, gravity, pi, q_mid), nonlinear_effects(lengths, gravity, pi, q_mid, v_mid)
