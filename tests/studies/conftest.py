"""Fixtures for the study tests: a private sessions root and a tiny grid whose second K2 diverges."""

from __future__ import annotations

from pathlib import Path

import pytest

#: LIMS Exp 2 (6 s) over K2 (0 makes the cable loop diverge within 0.3 s) and tau_m: 4 short runs.
TINY_GRID = ["study", "grid", "--robot", "lims_elbow", "--experiment", "exp2", "--vary", "K2=0,1.06",
             "--vary", "tau_m=3,5", "--constraint", "tau_exceed_s == 0", "--quiet"]
#: Columns that must not depend on where or when a run ran.
RESULT_PREFIXES = ("param.", "metric.", "cond.")


def results(rows: list[dict]) -> list[dict]:
    """Each row without its wall time and worker (which legitimately differ); nan as text so that nan == nan."""
    return [{k: "nan" if v != v else v for k, v in r.items()
             if k.startswith(RESULT_PREFIXES) or k in ("run", "status", "reason")} for r in rows]


@pytest.fixture
def root(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """An empty sessions root, also set as $CDM_CONSOLE_SESSIONS."""
    path = tmp_path / "sessions"
    monkeypatch.setenv("CDM_CONSOLE_SESSIONS", str(path))
    return path
