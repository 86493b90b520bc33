"""numba's `njit` and `register_jitable` for every kernel of the project, with two fixes applied.

Start-up: numba checks scipy's version when it is imported, and its first compilation (or cache
load) imports `numba.np.arraymath`, which imports scipy.linalg only to learn whether BLAS is there
(for np.cov-like reductions this project does not compile): together about 0.2 s and 20 MB of every
headless run. Importing both here with scipy hidden skips that (kernels write matrix products as
loops, sim/matvec.py, since numba's `@` calls BLAS through scipy).

Cache validity: numba keys a kernel's disk cache on its own source file only, so editing a law in
another file (a `register_jitable` function or a called kernel) would leave every kernel that
compiled it in loading stale machine code. Here every cache's source stamp also carries a digest
of all the project's kernel sources (the modules that import from this one), so any such edit
recompiles them all on their next use (and the run reports the cold cache).
"""

from __future__ import annotations

import hashlib
import os
import sys
from functools import cache
from pathlib import Path

_HIDE = "scipy" if "scipy" not in sys.modules else "scipy.linalg"
_hidden = "numba.np.arraymath" not in sys.modules and "scipy.linalg" not in sys.modules
if _hidden:
    sys.modules[_HIDE] = None  # type: ignore[assignment]
try:
    import numba.np.arraymath  # noqa: F401
    from numba import njit
    from numba.core import caching
    from numba.extending import register_jitable
finally:
    if _hidden:
        del sys.modules[_HIDE]

PACKAGE_DIR = Path(__file__).resolve().parent
_MARK = b"cdm_console.jit import"


def kernel_sources(package_dir: Path = PACKAGE_DIR) -> list[Path]:
    """The package's modules that compile kernels or laws (they import from this module)."""
    found = []
    for folder, subfolders, files in os.walk(package_dir):
        subfolders[:] = [name for name in subfolders if name != "__pycache__"]  # numba's cache files live there
        found += [Path(folder, name) for name in files if name.endswith(".py")]
    return sorted(path for path in found if _MARK in path.read_bytes())


@cache
def kernel_digest(package_dir: Path = PACKAGE_DIR) -> str:
    """sha256 over the path and text of every kernel source: changes whenever any kernel or law does."""
    digest = hashlib.sha256()
    for path in kernel_sources(package_dir):
        digest.update(str(path.relative_to(package_dir)).encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


def _stamped(locator: type) -> type:
    """`locator` whose source stamp also holds `kernel_digest()`."""

    def get_source_stamp(self: object) -> tuple[object, str]:
        return (locator.get_source_stamp(self), kernel_digest())

    return type(f"KernelDigest{locator.__name__}", (locator,), {"get_source_stamp": get_source_stamp})


if not getattr(caching.CacheImpl, "_cdm_console_stamped", False):
    caching.CacheImpl._locator_classes = [_stamped(cls) for cls in caching.CacheImpl._locator_classes]
    caching.CacheImpl._cdm_console_stamped = True

__all__ = ["kernel_digest", "kernel_sources", "njit", "register_jitable"]
