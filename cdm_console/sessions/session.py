"""Open a stored session: its metadata, its control-rate columns and its rendered frames.

A session cut short (killed recorder) opens like any other: it holds every chunk flushed before
the kill and reports `complete == False`.
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from cdm_console.sessions.format import ROW_PREFIX, chunk_paths, read_meta
from cdm_console.sessions.frames import Frames, concat_frames
from cdm_console.sessions.store import META_FILE, SessionError, existing_session_dir, session_names
from cdm_console.sessions.units import column_unit

#: The kinds of recorded columns, in the order exports list them.
KINDS = ("reference", "measurement", "command", "truth", "status")


@dataclass
class Session:
    """A recorded run, loaded into memory."""

    name: str
    path: Path
    meta: dict[str, Any]
    columns: dict[str, np.ndarray]
    """Control-rate columns ('t', 'reference.*', ...), one entry per tick."""
    frames: Frames
    warnings: list[str] = field(default_factory=list)
    """Problems met while reading (an unreadable chunk ends the data there)."""

    @property
    def complete(self) -> bool:
        """Whether the recorder closed the session (False: it was killed or crashed)."""
        return bool(self.meta.get("complete"))

    @property
    def t(self) -> np.ndarray:
        """Sim time of every row (s)."""
        return self.columns.get("t", np.zeros(0))

    @property
    def duration_s(self) -> float:
        """Recorded sim time span (s)."""
        return float(self.t[-1] - self.t[0]) if len(self.t) else 0.0

    @property
    def params(self) -> dict[str, Any]:
        """Parameter values at the start of the recording (declared units)."""
        return dict(self.meta.get("params") or {})

    @property
    def param_changes(self) -> list[dict[str, Any]]:
        """Live parameter changes during the recording: dicts with t, name, value (and `by`, who asked, when known)."""
        return list(self.meta.get("param_changes") or [])

    def changes_between(self, t_from: float | None = None, t_to: float | None = None) -> list[dict[str, Any]]:
        """The live changes with t_from ≤ t ≤ t_to (either bound optional)."""
        return [
            c for c in self.param_changes if (t_from is None or c["t"] >= t_from) and (t_to is None or c["t"] <= t_to)
        ]

    def require_rows(self, action: str) -> Session:
        """This session, or a `SessionError` saying there is nothing to `action` (a session with no rows)."""
        if not len(self.t):
            raise SessionError(f"session {self.name!r} holds no recorded rows; nothing to {action}")
        return self

    def unit(self, column: str) -> str:
        """Unit of a recorded column (as the simulation declared it, else from its name)."""
        return column_unit(column, self.meta.get("column_units"))

    def data_columns(self) -> list[str]:
        """Recorded column names other than 't', grouped by kind in `KINDS` order."""
        names = [c for c in self.columns if c != "t"]
        rank = {kind: i for i, kind in enumerate(KINDS)}
        return sorted(names, key=lambda c: (rank.get(c.split(".", 1)[0], len(KINDS)), names.index(c)))

    def window(self, t_from: float | None = None, t_to: float | None = None) -> dict[str, np.ndarray]:
        """The columns restricted to rows with t_from ≤ t ≤ t_to (either bound optional)."""
        mask = np.ones(len(self.t), dtype=bool)
        if t_from is not None:
            mask &= self.t >= t_from
        if t_to is not None:
            mask &= self.t <= t_to
        return {k: v[mask] for k, v in self.columns.items()}


def load_session(name: str, root: str | Path | None = None, *, times_only: bool = False) -> Session:
    """Read session `name` from the sessions root (see `store.sessions_root`).

    With `times_only`, only the 't' column is read (enough for listing: rows, span, completeness).
    """
    path = existing_session_dir(name, root)
    meta = read_meta(path / META_FILE)
    parts, warnings = _read_chunks(path, times_only)
    columns: dict[str, np.ndarray] = {}
    row_parts = [p for p in parts if ROW_PREFIX + "t" in p]
    for key in row_parts[0] if row_parts else ():
        if key.startswith(ROW_PREFIX):
            columns[key[len(ROW_PREFIX) :]] = np.concatenate([p[key] for p in row_parts])
    return Session(name, path, meta, columns, Frames(concat_frames(parts)), warnings)


def _read_chunks(path: Path, times_only: bool) -> tuple[list[dict[str, np.ndarray]], list[str]]:
    """Every readable chunk in order, stopping at the first unreadable or out-of-sequence one."""
    wanted = ("row_start", ROW_PREFIX + "t")
    parts: list[dict[str, np.ndarray]] = []
    warnings: list[str] = []
    rows = 0
    for chunk in chunk_paths(path):
        try:
            with np.load(chunk) as npz:
                arrays = {k: npz[k] for k in npz.files if not times_only or k in wanted}
        except (OSError, ValueError, zipfile.BadZipFile) as exc:
            warnings.append(f"{chunk.name}: unreadable ({exc}); data ends before it")
            break
        if int(arrays["row_start"]) != rows:
            warnings.append(f"{chunk.name}: starts at row {int(arrays['row_start'])}, expected {rows}; data ends here")
            break
        parts.append(arrays)
        rows += len(arrays.get(ROW_PREFIX + "t", ()))
    return parts, warnings


def list_sessions(root: str | Path | None = None, unreadable: dict[str, str] | None = None) -> list[Session]:
    """Every readable stored session with its metadata and times only (sorted by name); each one whose
    session.yaml is refused goes into `unreadable` (name -> the one-line reason) when given."""
    sessions = []
    for name in session_names(root):
        try:
            sessions.append(load_session(name, root, times_only=True))
        except SessionError as exc:
            if unreadable is not None:
                unreadable[name] = str(exc)
    return sessions


def change_line(change: dict[str, Any]) -> str:
    """One live change in words: when, what, and who asked for it when the recording knows."""
    by = change.get("by")
    who = f" (by client {by['client']}, {by['role']}, {by['address']})" if isinstance(by, dict) else ""
    return f"t = {change['t']:.3f} s: {change['name']} = {change['value']}{who}"
