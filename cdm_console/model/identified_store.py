"""Rigid-body terms identified from Pinocchio, kept on disk so that a run of an unchanged model starts
without importing Pinocchio.

An entry is named by a digest of everything its identification reads: the caller's inputs (the URDF
text and the robot-file values it is checked against), the source it runs (`SOURCES`) and the
installed Pinocchio. A new digest identifies from live Pinocchio, which checks the result there as
before, and stores the arrays; the same digest loads them bit for bit. An identification that fails
its check stores nothing, so a refused model is refused again on every run.

Entries are numpy `.npz` files under $CDM_CONSOLE_CACHE, else the user's cache directory. A folder
that cannot be written only costs the next run its identification; an unreadable entry is replaced.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import tempfile
import zipfile
from collections.abc import Callable, Iterable
from functools import cache
from pathlib import Path

import numpy as np
import platformdirs

CACHE_ENV = "CDM_CONSOLE_CACHE"
PACKAGE_DIR = Path(__file__).resolve().parent.parent
#: The source an identification runs: the model package and what it imports from the rest of the package.
SOURCES = ("model", "jit.py", "params.py", "resources.py", "sim/small_linalg.py")

Input = str | float | int | np.ndarray


def store_dir() -> Path:
    """Where entries live: $CDM_CONSOLE_CACHE, else `identified/` in the user's cache directory."""
    chosen = os.environ.get(CACHE_ENV)
    return Path(chosen) if chosen else Path(platformdirs.user_cache_dir("cdm-console")) / "identified"


def _pinocchio_stamp() -> str:
    """The installed Pinocchio, found without importing it (its package's path, size and time)."""
    spec = importlib.util.find_spec("pinocchio")
    origin = spec.origin if spec is not None else None
    if origin is None:
        return "no pinocchio"
    stat = os.stat(origin)
    return f"{origin}:{stat.st_size}:{stat.st_mtime_ns}"


def _source_files() -> list[Path]:
    """Every file of `SOURCES`, in a fixed order."""
    found = []
    for name in SOURCES:
        path = PACKAGE_DIR / name
        found += sorted(path.rglob("*.py")) if path.is_dir() else [path]
    return found


@cache
def _code_stamp() -> bytes:
    """A digest of the identifying source and of the installed Pinocchio (read once per process)."""
    h = hashlib.sha256(_pinocchio_stamp().encode())
    for source in _source_files():
        h.update(source.read_bytes())
    return h.digest()


def _entry_name(kind: str, inputs: Iterable[Input]) -> str:
    """The entry name of `kind` identified from `inputs` by this source tree and this Pinocchio."""
    h = hashlib.sha256(f"{kind}\0".encode() + _code_stamp())
    for value in inputs:
        if isinstance(value, np.ndarray):
            array = np.ascontiguousarray(value, dtype=float)
            h.update(f"\0array{array.shape}".encode() + array.tobytes())
        else:
            h.update(f"\0{type(value).__name__}:{value!r}".encode())
    return f"{kind}-{h.hexdigest()[:32]}"


def identified(kind: str, inputs: Iterable[Input],
               identify: Callable[[], dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """The arrays `identify()` returns for these inputs: loaded when stored, else identified and stored."""
    path = store_dir() / f"{_entry_name(kind, inputs)}.npz"
    try:
        with np.load(path, allow_pickle=False) as entry:
            return {name: entry[name] for name in entry.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile):  # not stored yet, or unreadable: identify again
        pass
    arrays = identify()
    _store(path, arrays)
    return arrays


def _store(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """Write the entry whole or not at all (a temporary file renamed), so parallel runs never read half."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle, part = tempfile.mkstemp(dir=path.parent, suffix=".part")
    except OSError:  # an unwritable cache only costs the next run this identification
        return
    try:
        with os.fdopen(handle, "wb") as file:
            np.savez(file, **arrays)
        os.replace(part, path)
    except OSError:
        Path(part).unlink(missing_ok=True)
