"""What a run derives from unchanged inputs, kept on disk so that the next run starts without the
libraries that derived it: rigid-body terms identified from Pinocchio, and validated robot files
(without pydantic and YAML).

An entry is named by a digest of everything its derivation reads: the caller's inputs (the URDF
text and the robot-file values it is checked against, or a robot file's bytes), the source it runs
(`SOURCES`) and the installed libraries it calls (`LIBRARIES`). A new digest derives, with every
check as before, and stores the arrays; the same digest loads them bit for bit. A derivation that
fails its check stores nothing, so a refused model or file is refused again on every run.

Entries are numpy `.npz` files under $CDM_CONSOLE_CACHE, else the user's cache directory. A folder
that cannot be written only costs the next run its derivation; an unreadable entry is replaced.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
import tempfile
import zipfile
from collections.abc import Callable, Iterable
from functools import cache
from pathlib import Path

import numpy as np
import platformdirs

CACHE_ENV = "CDM_CONSOLE_CACHE"
PACKAGE_DIR = Path(__file__).resolve().parent.parent
#: The source a derivation runs: the model package and what it imports from the rest of the package.
SOURCES = ("model", "jit.py", "params.py", "resources.py", "sim/small_linalg.py")
#: The installed libraries a derivation calls, stamped without importing them.
LIBRARIES = ("pinocchio", "pydantic", "pydantic_core", "yaml")

Input = str | bytes | float | int | np.ndarray


def store_dir() -> Path:
    """Where entries live: $CDM_CONSOLE_CACHE, else `derived/` in the user's cache directory."""
    chosen = os.environ.get(CACHE_ENV)
    return Path(chosen) if chosen else Path(platformdirs.user_cache_dir("cdm-console")) / "derived"


def _library_stamp(name: str) -> str:
    """An installed library, found without importing it (its package's path, size and time)."""
    spec = importlib.util.find_spec(name)
    origin = spec.origin if spec is not None else None
    if origin is None:
        return f"no {name}"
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
    """A digest of the deriving source, the installed libraries and Python (read once per process)."""
    h = hashlib.sha256("\0".join([sys.version, *map(_library_stamp, LIBRARIES)]).encode())
    for source in _source_files():
        h.update(source.read_bytes())
    return h.digest()


def _entry_name(kind: str, inputs: Iterable[Input]) -> str:
    """The entry name of `kind` derived from `inputs` by this source tree and these libraries."""
    h = hashlib.sha256(f"{kind}\0".encode() + _code_stamp())
    for value in inputs:
        if isinstance(value, np.ndarray):
            array = np.ascontiguousarray(value, dtype=float)
            h.update(f"\0array{array.shape}".encode() + array.tobytes())
        elif isinstance(value, bytes):
            h.update(f"\0bytes{len(value)}:".encode() + value)
        else:
            h.update(f"\0{type(value).__name__}:{value!r}".encode())
    return f"{kind}-{h.hexdigest()[:32]}"


def derived(kind: str, inputs: Iterable[Input], derive: Callable[[], dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """The arrays `derive()` returns for these inputs: loaded when stored, else derived and stored."""
    path = store_dir() / f"{_entry_name(kind, inputs)}.npz"
    try:
        with np.load(path, allow_pickle=False) as entry:
            return {name: entry[name] for name in entry.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile):  # not stored yet, or unreadable: derive again
        pass
    arrays = derive()
    _store(path, arrays)
    return arrays


def _store(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """Write the entry whole or not at all (a temporary file renamed), so parallel runs never read half."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle, part = tempfile.mkstemp(dir=path.parent, suffix=".part")
    except OSError:  # an unwritable cache only costs the next run this derivation
        return
    try:
        with os.fdopen(handle, "wb") as file:
            np.savez(file, **arrays)
        os.replace(part, path)
    except OSError:
        Path(part).unlink(missing_ok=True)
