"""A fingerprint of the numerical platform: the BLAS/LAPACK kernels, SIMD maths and library versions.

Closed-loop runs with quantised sensors turn last-bit differences into visible ones (a load cell
reading one quantum apart), and OpenBLAS picks its kernels by CPU (SkylakeX, Haswell, Zen, ...).
The golden metrics are promised to 1e-9 on the platform that recorded them and within a measured
spread elsewhere; this fingerprint tells the two apart by computing what the simulations compute.
"""

from __future__ import annotations

import hashlib
from importlib.metadata import version

import numpy as np


def fingerprint() -> str:
    """16 hex digits: the bits of small SVDs, solves, products and transcendental ufuncs, and versions."""
    rng = np.random.default_rng(2026)
    digest = hashlib.sha256()
    for _ in range(20):
        jac, square = rng.normal(size=(3, 6)), rng.normal(size=(6, 6))
        u, s, vt = np.linalg.svd(jac)
        for array in (u, s, vt, jac @ jac.T, square @ square, np.linalg.solve(square, jac.T), np.linalg.pinv(jac)):
            digest.update(np.ascontiguousarray(array).tobytes())
    angles = rng.uniform(-10, 10, 4096)
    for function in (np.sin, np.cos, np.exp, np.tanh, np.arctan2):
        values = function(angles, angles[::-1]) if function is np.arctan2 else function(angles)
        digest.update(values.tobytes())
    for package in ("numpy", "scipy", "pin", "numba"):
        digest.update(version(package).encode())
    return digest.hexdigest()[:16]
