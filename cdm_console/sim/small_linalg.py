"""Matrix times vector and a Cholesky solve inside compiled kernels, as plain loops.

numba compiles `matrix @ vector` and `np.linalg.solve` to BLAS/LAPACK calls that it finds through
scipy, so a kernel written with them imports scipy (about 0.1 s and 20 MB) when it is loaded from
its cache; the kernels call these instead (the matrices are at most 24 x 24).
"""

from __future__ import annotations

import math

import numpy as np

from cdm_console.jit import njit


@njit(cache=True)
def matvec(matrix: np.ndarray, vector: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """matrix @ vector, summed left to right."""
    result = np.zeros(matrix.shape[0])
    for i in range(matrix.shape[0]):
        total = 0.0
        for j in range(matrix.shape[1]):
            total += matrix[i, j] * vector[j]
        result[i] = total
    return result


@njit(cache=True)
def cholesky_solve(matrix: np.ndarray, rhs: np.ndarray) -> bool:  # pragma: no cover - compiled
    """Solve matrix x = rhs for a symmetric positive definite matrix, x written into rhs.

    The lower triangle of `matrix` is overwritten by L (matrix = L L^T). False, with rhs left as it
    was, when the matrix is not positive definite.
    """
    n = rhs.shape[0]
    lower = matrix
    for j in range(n):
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
    for i in range(n):
        for k in range(i):
            rhs[i] -= lower[i, k] * rhs[k]
        rhs[i] /= lower[i, i]
    for i in range(n - 1, -1, -1):
        for k in range(i + 1, n):
            rhs[i] -= lower[k, i] * rhs[k]
        rhs[i] /= lower[i, i]
    return True
