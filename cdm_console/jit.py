"""`njit` and `register_jitable` for every kernel of the project: ahead-of-time compiled kernels when
they are fresh, numba's JIT otherwise.

Ahead of time: a kernel declares the signatures its Python callers use (`@njit(cache=True,
aot=("f8(f8[:], f8)",))`); the install compiles those into one extension module (`cdm_console.aot`,
numba's pycc), stamped with `kernel_digest()`. A process whose first kernel module finds that
module built from the kernel sources it has runs without numba at all: each declared kernel calls
its compiled twin when the arguments have a declared type, and anything else (an undeclared
kernel, other argument types) switches the process to numba's JIT first, replacing every kernel
object by its numba dispatcher, so the kernels still call one another compiled. A missing or stale
build (a kernel source edited since) runs the JIT and says so once (`kernel_note`);
`CDM_CONSOLE_KERNELS=jit` asks for the JIT.

numba itself, when used: it checks scipy's version when imported, and its first compilation (or
cache load) imports `numba.np.arraymath`, which imports scipy.linalg only to learn whether BLAS is
there: about 0.2 s and 20 MB of a run, skipped by importing both with scipy hidden (kernels write
matrix products as loops, sim/small_linalg.py, since numba's `@` calls BLAS through scipy). numba
keys a kernel's disk cache on its own source file only, so editing a law in another file would
leave every kernel that compiled it loading stale machine code; every cache's source stamp here
also carries `kernel_digest()`, so any such edit recompiles them all on next use.
"""

from __future__ import annotations

import hashlib
import importlib
import os
import re
import sys
from collections.abc import Callable
from functools import cache
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

PACKAGE_DIR = Path(__file__).resolve().parent
_MARK = b"cdm_console.jit import"
AOT_MODULE = "cdm_console.aot"
"""The extension module the install builds (setup.py, `cdm_console.aot_build`)."""
KERNELS_ENV = "CDM_CONSOLE_KERNELS"
"""'jit' runs numba's JIT even where the compiled kernels are fresh."""
REBUILD = "pip install -e . in the source tree, or python -m cdm_console.aot_build"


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


def export_name(function: Callable[..., Any], index: int) -> str:
    """The compiled module's name for a kernel's index-th declared signature."""
    return f"{function.__module__}.{function.__qualname__}".replace(".", "__") + f"__{index}"


def aot_stamp(module: ModuleType) -> str:
    """The `kernel_digest()` a compiled module was built from (its `digest_byte` export)."""
    return bytes(module.digest_byte(i) for i in range(32)).hex()


class _State:
    """This process's choice: the compiled module (None: numba's JIT) and why, decided once."""

    decided = False
    aot: ModuleType | None = None
    note: str | None = None
    kernels: list[AotKernel] = []  # noqa: RUF012 - one process-wide list
    laws: list[Callable[..., Any]] = []  # noqa: RUF012
    intrinsics: list[DeferredIntrinsic] = []  # noqa: RUF012
    declared: list[tuple[Callable[..., Any], tuple[str, ...]]] = []  # noqa: RUF012


def _decide() -> None:
    """Load the compiled module if it is fresh; otherwise note why the JIT runs."""
    _State.decided = True
    if os.environ.get(KERNELS_ENV) == "jit":
        return
    try:
        module = importlib.import_module(AOT_MODULE)
    except ImportError:
        _State.note = (f"cdm-console: the compiled kernels are not built, numba's JIT runs instead (slower start); "
                       f"build them: {REBUILD}")
        return
    if aot_stamp(module) != kernel_digest():
        _State.note = (f"cdm-console: the compiled kernels are stale (a kernel source changed since they were "
                       f"built), numba's JIT runs instead (slower start); rebuild: {REBUILD}")
        return
    _State.aot = module


def compiled_module() -> ModuleType | None:
    """The fresh compiled-kernel module this process uses, or None where it runs numba's JIT."""
    if not _State.decided:
        _decide()
    return _State.aot


def kernel_note() -> str | None:
    """Once per process: one line saying the compiled kernels are missing or stale, if that is so."""
    note, _State.note = _State.note, None
    return note


class AotKernel:
    """A kernel in a process that runs the compiled module: its compiled twin where the arguments fit."""

    def __init__(self, function: Callable[..., Any], options: dict[str, Any], signatures: tuple[str, ...]) -> None:
        self.py_func, self.options = function, options
        self.dispatcher: Any = None
        self.__name__, self.__qualname__, self.__doc__ = function.__name__, function.__qualname__, function.__doc__
        self.__module__ = function.__module__
        self._variants: list[tuple[Callable[..., Any], int, tuple[Callable[[Any], bool], ...]]] = []
        for index, signature in enumerate(signatures):
            compiled = getattr(_State.aot, export_name(function, index), None)
            if compiled is not None:
                self._variants.append((compiled, *argument_checks(signature)))

    def __call__(self, *args: Any) -> Any:
        if self.dispatcher is None:
            for compiled, arity, checks in self._variants:
                if len(args) != arity:
                    continue
                for check, value in zip(checks, args):  # noqa: B905 - lengths are equal here
                    if not check(value):
                        break
                else:
                    return compiled(*args)
            _to_jit()
        return self.dispatcher(*args)


def argument_checks(signature: str) -> tuple[int, tuple[Callable[[Any], bool], ...]]:
    """(arity, per-argument checks) of a declared signature."""
    checks = []
    for part in _split(signature):
        check = _argument_check(part.replace(" ", ""))
        if check is None:
            raise TypeError(f"compiled-kernel signature {signature!r}: argument {part!r} is not one of f8, i8, b1, "
                            "an f8 or i8 array of any layout (f8[:], f8[:,:], ...) or UniTuple(<one of these>, n)")
        checks.append(check)
    return len(checks), tuple(checks)


def _argument_check(spelling: str) -> Callable[[Any], bool] | None:
    """A test that a Python value is one the compiled twin takes as `spelling` exactly (None: not supported)."""
    if spelling in _SCALARS:
        return _SCALARS[spelling]
    if array := re.fullmatch(r"(f8|i8)\[(:(?:,:)*)\]", spelling):
        dtype, ndim = np.dtype(array.group(1)), array.group(2).count(":")
        return lambda v: type(v) is np.ndarray and v.dtype == dtype and v.ndim == ndim
    if (unituple := re.fullmatch(r"UniTuple\((\w+),(\d+)\)", spelling)) and unituple.group(1) in _SCALARS:
        inner, count = _SCALARS[unituple.group(1)], int(unituple.group(2))
        return lambda v: type(v) is tuple and len(v) == count and all(map(inner, v))
    return None


_SCALARS: dict[str, Callable[[Any], bool]] = {
    "f8": lambda v: isinstance(v, float),
    "i8": lambda v: type(v) is int or isinstance(v, np.integer),
    "b1": lambda v: type(v) is bool or type(v) is np.bool_,
}


def _split(signature: str) -> list[str]:
    """The top-level argument spellings of 'ret(a, b, ...)' (brackets inside an argument stay)."""
    depth, open_at = 0, len(signature) - 1
    for open_at in range(len(signature) - 1, -1, -1):  # the parenthesis that matches the final one
        depth += {")": 1, "]": 1, "(": -1, "[": -1}.get(signature[open_at], 0)
        if depth == 0:
            break
    parts, depth, start = [], 0, open_at + 1
    for i in range(open_at + 1, len(signature) - 1):
        char = signature[i]
        depth += {"(": 1, "[": 1, ")": -1, "]": -1}.get(char, 0)
        if char == "," and depth == 0:
            parts.append(signature[start:i].strip())
            start = i + 1
    parts.append(signature[start : len(signature) - 1].strip())
    return [p for p in parts if p]


@cache
def numba_module() -> ModuleType:
    """numba, imported with scipy hidden and every cache stamped with `kernel_digest()`."""
    hide = "scipy" if "scipy" not in sys.modules else "scipy.linalg"
    hidden = "numba.np.arraymath" not in sys.modules and "scipy.linalg" not in sys.modules
    if hidden:
        sys.modules[hide] = None  # type: ignore[assignment]
    try:
        import numba
        import numba.extending
        import numba.np.arraymath
        from numba.core import caching
    finally:
        if hidden:
            del sys.modules[hide]
    if not getattr(caching.CacheImpl, "_cdm_console_stamped", False):
        caching.CacheImpl._locator_classes = [_stamped(cls) for cls in caching.CacheImpl._locator_classes]
        caching.CacheImpl._cdm_console_stamped = True
    return numba


def _stamped(locator: type) -> type:
    """`locator` whose source stamp also holds `kernel_digest()`."""

    def get_source_stamp(self: object) -> tuple[object, str]:
        return (locator.get_source_stamp(self), kernel_digest())

    return type(f"KernelDigest{locator.__name__}", (locator,), {"get_source_stamp": get_source_stamp})


def _to_jit() -> None:
    """Switch this process to numba's JIT: every law registered, every kernel object replaced by its dispatcher
    (and every deferred intrinsic by numba's), wherever a module holds one."""
    if _State.aot is None and all(k.dispatcher is not None for k in _State.kernels):
        return
    numba = numba_module()
    _State.aot = None
    for law in _State.laws:
        numba.extending.register_jitable(law)
    replaced: dict[int, Any] = {}
    for deferred in _State.intrinsics:
        replaced[id(deferred)] = numba.extending.intrinsic(deferred.typer)
    for kernel in _State.kernels:
        kernel.dispatcher = numba.njit(**kernel.options)(kernel.py_func)
        replaced[id(kernel)] = kernel.dispatcher
    for module in list(sys.modules.values()):
        namespace = getattr(module, "__dict__", None)
        if not isinstance(namespace, dict):
            continue
        for name, value in list(namespace.items()):
            if id(value) in replaced and isinstance(value, AotKernel | DeferredIntrinsic):
                namespace[name] = replaced[id(value)]


def njit(*, aot: tuple[str, ...] = (), **options: Any) -> Callable[[Callable[..., Any]], Any]:
    """numba's `njit(**options)`, with the signatures (numba's spelling) its Python callers use for the
    ahead-of-time build; a kernel only other kernels call declares none."""

    def decorate(function: Callable[..., Any]) -> Any:
        if aot:
            _State.declared.append((function, aot))
        if compiled_module() is None:
            return numba_module().njit(**options)(function)
        kernel = AotKernel(function, options, aot)
        _State.kernels.append(kernel)
        return kernel

    return decorate


def register_jitable(function: Callable[..., Any]) -> Callable[..., Any]:
    """numba's `register_jitable` (a law kernels call and Python calls as it is), registered when the JIT runs."""
    if compiled_module() is None:
        return numba_module().extending.register_jitable(function)
    _State.laws.append(function)
    return function


class DeferredIntrinsic:
    """An intrinsic in a process that runs the compiled module: only the JIT needs it (`_to_jit` makes it)."""

    def __init__(self, typer: Callable[..., Any]) -> None:
        self.typer = typer

    def __call__(self, *args: Any) -> Any:
        raise TypeError(f"{self.typer.__name__} is a numba intrinsic: only compiled kernels can call it")


def intrinsic(typer: Callable[..., Any]) -> Any:
    """numba's `intrinsic(typer)` (LLVM code a kernel calls), deferred in a process on the compiled kernels."""
    if compiled_module() is None:
        return numba_module().extending.intrinsic(typer)
    deferred = DeferredIntrinsic(typer)
    _State.intrinsics.append(deferred)
    return deferred


def declared() -> list[tuple[Callable[..., Any], tuple[str, ...]]]:
    """(Python function, signatures) of every kernel imported so far that declares an ahead-of-time build."""
    return list(_State.declared)


__all__ = ["intrinsic", "kernel_digest", "kernel_note", "kernel_sources", "njit", "register_jitable"]
