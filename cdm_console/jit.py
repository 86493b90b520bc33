"""numba's `njit` and `register_jitable`, imported so that numba starts without scipy.linalg.

numba's first compilation (or cache load) imports `numba.np.arraymath`, which imports
scipy.linalg only to learn whether BLAS is there (for np.cov-like reductions this project does not
compile): about 0.15 s and 20 MB of every headless run. Importing that module here with
scipy.linalg hidden skips it; linear algebra inside kernels (np.linalg, @) still finds scipy
when it is compiled, since the hiding ends at once. Kernel modules import njit from here.
"""

from __future__ import annotations

import sys

from numba import njit
from numba.extending import register_jitable

if "numba.np.arraymath" not in sys.modules and "scipy.linalg" not in sys.modules:
    sys.modules["scipy.linalg"] = None  # type: ignore[assignment]
    try:
        import numba.np.arraymath  # noqa: F401
    finally:
        del sys.modules["scipy.linalg"]

__all__ = ["njit", "register_jitable"]
