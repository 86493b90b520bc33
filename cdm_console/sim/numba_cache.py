"""Whether this process paid for compiling: the project's numba kernels that missed their disk cache.

Where numba's JIT runs (asked for, or the compiled kernels missing or stale: `jit.py`), it compiles a kernel on its
first call unless its cache (beside the source, in __pycache__, or under $NUMBA_CACHE_DIR) holds it:
the first such run after a change compiles, later runs load. The commands report a cold cache, and
why the JIT runs, instead of paying for it silently.
"""

from __future__ import annotations

import sys


def compiled_in_this_process() -> list[str]:
    """Qualified names of the project's numba functions compiled here rather than loaded from cache."""
    if "numba" not in sys.modules:
        return []
    from numba.core.registry import CPUDispatcher

    names = set()
    for name, module in list(sys.modules.items()):
        if not name.startswith("cdm_console") or module is None:
            continue
        for value in list(vars(module).values()):
            if isinstance(value, CPUDispatcher) and value.stats.cache_misses:
                names.add(f"{value.py_func.__module__}.{value.py_func.__qualname__}")
    return sorted(names)


_reported: set[str] = set()


def cold_cache_note() -> str | None:
    """One line for stderr when this process compiled kernels not reported yet (a cold cache) or runs the JIT
    kernels because the compiled ones are missing or stale (`jit.kernel_note`), else None."""
    from cdm_console import jit  # here: `--help` imports this module, and jit imports numpy

    stale = jit.kernel_note()
    names = [n for n in compiled_in_this_process() if n not in _reported]
    _reported.update(names)
    cold = (f"numba cache was cold: compiled {len(names)} kernels in this run "
            f"({', '.join(n.rsplit('.', 1)[-1] for n in names)}); they are cached now, later runs start warm"
            if names else None)
    if stale is None:
        return None if cold is None else f"cdm-console: {cold}"
    return stale if cold is None else f"{stale}; {cold}"
