"""The export formats by name, for the CLI's `--format` and the console's download buttons."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from cdm_console.sessions.export_csv import export_csv
from cdm_console.sessions.export_mcap import export_mcap
from cdm_console.sessions.session import Session

Exporter = Callable[..., int]
"""exporter(session, out: Path, *, t_from=None, t_to=None) -> rows or messages written."""

EXPORTERS: dict[str, Exporter] = {"csv": export_csv, "mcap": export_mcap}


def export(session: Session, fmt: str, out: Path, *, t_from: float | None = None, t_to: float | None = None) -> int:
    """Write `session` to `out` in format `fmt` ('csv' or 'mcap'); ValueError names the formats."""
    try:
        exporter = EXPORTERS[fmt]
    except KeyError:
        raise ValueError(f"unknown export format {fmt!r}; choose one of {', '.join(EXPORTERS)}") from None
    return exporter(session.require_rows("export"), out, t_from=t_from, t_to=t_to)
