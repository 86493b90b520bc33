"""The export formats by name, for the CLI's `--format` and the console's download buttons.

Each exporter is imported when it is used (the MCAP writer is not needed to list the commands).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from cdm_console.sessions.store import SessionError

if TYPE_CHECKING:
    from cdm_console.sessions.session import Session

Exporter = Callable[..., int]
"""exporter(session, out: Path, *, t_from=None, t_to=None) -> rows or messages written."""

EXPORTERS: dict[str, str] = {"csv": "cdm_console.sessions.export_csv:export_csv",
                             "mcap": "cdm_console.sessions.export_mcap:export_mcap"}
"""Format name -> 'module:function' of its exporter."""


def exporter(fmt: str) -> Exporter:
    """The exporter of format `fmt`; ValueError names the formats."""
    try:
        module, name = EXPORTERS[fmt].split(":")
    except KeyError:
        raise ValueError(f"unknown export format {fmt!r}; choose one of {', '.join(EXPORTERS)}") from None
    return getattr(importlib.import_module(module), name)


def export(session: Session, fmt: str, out: Path, *, t_from: float | None = None, t_to: float | None = None) -> int:
    """Write `session` to `out` in format `fmt` ('csv' or 'mcap'); ValueError names the formats."""
    write = exporter(fmt)
    if not len(session.require_rows("export").window(t_from, t_to)["t"]):
        raise SessionError(f"session {session.name!r} has no rows between --from {t_from} and --to {t_to} "
                           f"(it spans {session.t[0]:.3f} to {session.t[-1]:.3f} s)")
    return write(session, out, t_from=t_from, t_to=t_to)
