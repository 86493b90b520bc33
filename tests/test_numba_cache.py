"""A cold numba cache is reported (once), not paid silently."""

from __future__ import annotations

import importlib
from pathlib import Path

import pytest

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
