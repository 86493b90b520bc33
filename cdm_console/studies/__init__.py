"""Studies: declared sets of runs of one robot kit (grids, Monte-Carlo draws, tuning) on a Dask cluster.

A study is a base run plus the points to run it at; each point is run by a pure function of
(robot file contents, experiment, controller, calibration, parameter values) on any Dask worker
(`evaluate`; the cluster from `cluster`, the study's course in `engine`), and its row (parameters,
metrics, sufficient-condition checks, status and reason, and on request its recorded session)
lands in `sessions/studies/<name>/`.
"""

from __future__ import annotations

from pathlib import Path

from cdm_console.sessions.store import sessions_root

__all__ = ["studies_root"]


def studies_root(root: str | Path | None = None) -> Path:
    """The folder holding every study (here, not in `store`, so that `--help` names it without numpy)."""
    return sessions_root(root) / "studies"
