"""Matrix times vector inside compiled kernels, as a plain loop.

numba compiles `matrix @ vector` to a BLAS call that it finds through scipy, so a kernel written
with `@` imports scipy (about 0.1 s and 20 MB) when it is loaded from its cache; the kernels call
this instead.
"""

from __future__ import annotations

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
