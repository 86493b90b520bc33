"""numba's `njit` and `register_jitable`, imported so that numba starts without loading scipy.

numba checks scipy's version when it is imported, and its first compilation (or cache load)
imports `numba.np.arraymath`, which imports scipy.linalg only to learn whether BLAS is there (for
np.cov-like reductions this project does not compile): together about 0.2 s and 20 MB of every
headless run. Importing both here with scipy hidden skips that; linear algebra inside kernels
(np.linalg, @) still finds scipy when it is compiled, since the hiding ends at once. Kernel
modules import njit from here.
"""

from __future__ import annotations

import sys

_HIDE = "scipy" if "scipy" not in sys.modules else "scipy.linalg"
_hidden = "numba.np.arraymath" not in sys.modules and "scipy.linalg" not in sys.modules
if _hidden:
    sys.modules[_HIDE] = None  # type: ignore[assignment]
try:
    import numba.np.arraymath  # noqa: F401
    from numba import njit
    from numba.extending import register_jitable
finally:
    if _hidden:
        del sys.modules[_HIDE]

__all__ = ["njit", "register_jitable"]
