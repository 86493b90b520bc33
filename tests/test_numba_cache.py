"""A cold numba cache is reported (once), not paid silently."""

from __future__ import annotations

import importlib
import re
import sys
from pathlib import Path

import pytest

from cdm_console import jit
from cdm_console.sim.numba_cache import cold_cache_note


def test_a_kernel_compiled_in_this_process_is_reported_once(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "cdm_console_probe_cold.py").write_text(
        "from numba import njit\n\n\n@njit(cache=True)\ndef twice(x):\n    return 2.0 * x\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    probe = importlib.import_module("cdm_console_probe_cold")
    assert probe.twice(2.0) == 4.0
    note = cold_cache_note()
    assert note is not None and "cache was cold" in note and "twice" in note
    assert cold_cache_note() is None


def _fresh_probe(name: str) -> object:
    sys.modules.pop(name, None)
    return importlib.import_module(name)


def test_a_changed_kernel_source_anywhere_in_the_package_invalidates_every_cached_kernel(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """numba alone keys a cache on the kernel's own file; ours also on the digest of every kernel source."""
    (tmp_path / "cdm_console_probe_digest.py").write_text(
        "from cdm_console.jit import njit\n\n\n@njit(cache=True)\ndef thrice(x):\n    return 3.0 * x\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    first = _fresh_probe("cdm_console_probe_digest")
    assert first.thrice(1.0) == 3.0 and first.thrice.stats.cache_misses
    again = _fresh_probe("cdm_console_probe_digest")
    assert again.thrice(1.0) == 3.0 and again.thrice.stats.cache_hits and not again.thrice.stats.cache_misses
    monkeypatch.setattr(jit, "kernel_digest", lambda: "a law was edited")
    edited = _fresh_probe("cdm_console_probe_digest")
    assert edited.thrice(1.0) == 3.0 and edited.thrice.stats.cache_misses and not edited.thrice.stats.cache_hits


def test_every_module_that_compiles_is_in_the_digest() -> None:
    """A kernel or law module that imported numba directly would escape the digest (and load stale code)."""
    compiling = {path for path in jit.PACKAGE_DIR.rglob("*.py")
                 if re.search(r"@njit|register_jitable\(|@register_jitable", path.read_text(encoding="utf-8"))}
    assert compiling - {jit.PACKAGE_DIR / "jit.py"} <= set(jit.kernel_sources())
    assert jit.PACKAGE_DIR / "model" / "lims" / "cables.py" in jit.kernel_sources()


def test_the_digest_follows_the_text_of_a_law(tmp_path: Path) -> None:
    law = tmp_path / "laws.py"
    law.write_text("from cdm_console.jit import register_jitable\n# tension = k * stretch\n")
    before = jit.kernel_digest.__wrapped__(tmp_path)
    law.write_text("from cdm_console.jit import register_jitable\n# tension = 2 * k * stretch\n")
    assert jit.kernel_digest.__wrapped__(tmp_path) != before
