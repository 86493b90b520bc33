"""Record a running `Simulation` into a session, incrementally and crash-safely.

Call `update()` every tick or every few ticks. Every 20 ms of sim time it takes the rows recorded
since its last take (`sim.record(start)`) and a rendered frame (`sim.snapshot()`); whenever half a
second of sim time or of wall time has gathered it takes the rows up to now and writes them as a
chunk. A killed process therefore loses less than 0.5 s plus the sim time between two `update()`
calls (one control tick for `run --save`, which updates every tick; one rendered frame's worth in
the console): the flush happens at the first update at least 0.5 s after the last one, and each
chunk ends at the row of its update. On other ticks it only reads `sim.t`. A reset of the run
(time going back, or the record no longer holding the last row taken) ends the session.
`close()` takes and writes the rest and marks the session complete.

Overwriting (`force`) records into a hidden `.<name>.new-*` folder beside the old session and swaps
it into place only once its first rows are on disk, so a new session that ends empty (and is
discarded) leaves the old one as it was.
"""

from __future__ import annotations

import datetime as dt
import os
import shutil
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from cdm_console import __version__
from cdm_console.sessions.format import (
    CHUNKS_DIR,
    FORMAT_VERSION,
    ROW_PREFIX,
    chunk_path,
    plain,
    write_npz_atomic,
    write_yaml_atomic,
)
from cdm_console.sessions.frames import FrameBuffer
from cdm_console.sessions.store import META_FILE, RETIRED_MARK, STAGING_MARK, SessionError, session_dir
from cdm_console.sim.simulation import Simulation

Authors = Callable[[int], "dict[str, Any] | None"]
"""Who asked for the change at an index of the run's parameter-change log (None: unknown)."""


def _utc_now() -> str:
    return dt.datetime.now(dt.UTC).isoformat(timespec="milliseconds")


def _row_values(rows: dict[str, np.ndarray]) -> np.ndarray:
    """The first row of `rows` as one float vector (for comparing rows)."""
    return np.array([v[0] for v in rows.values()], dtype=float)


class SessionWriter:
    """One session being recorded from one simulation; open with `SessionWriter.open`."""

    def __init__(self, sim: Simulation, path: Path, *, flush_interval_s: float, frame_interval_s: float,
                 authors: Authors | None = None, staging: Path | None = None) -> None:
        self.sim = sim
        self._authors = authors
        self.path = path
        """The session's folder (while an overwrite is not yet committed, the old session's)."""
        self._dir = staging or path
        """Where the files are written: `staging` until the first rows replace the old session."""
        self.flush_interval_s = flush_interval_s
        self.frame_interval_s = frame_interval_s
        self.closed = False
        self.discarded = False
        """Set by `close` when nothing was recorded: the session folder is removed, not kept empty."""
        self._row_next = len(sim.record(0).get("t", ()))  # the next sim row to take
        self._rows_written = 0
        self._pending: list[dict[str, np.ndarray]] = []
        self._last_row: dict[str, np.ndarray] | None = None
        self._change_next = len(sim.param_changes())
        self._frames = FrameBuffer()
        self._last_frame_t = -np.inf
        self._chunk_index = 0
        self._last_flush_wall = time.monotonic()
        self._last_flush_t = sim.t
        self.t_start = sim.t
        self.t_seen = sim.t
        """Sim time at the latest `update()`."""
        self.meta: dict[str, Any] = {
            "format": FORMAT_VERSION,
            "name": path.name,
            "package_version": __version__,
            "created_utc": _utc_now(),
            "ended_utc": None,
            "complete": False,
            "ended_by": None,
            **plain(sim.metadata()),
            "control_dt": float(sim.control_dt),
            "t_start": float(sim.t),
            "plot_specs": [
                {
                    "title": p.title,
                    "signals": list(p.signals),
                    "unit": p.unit,
                    "labels": list(p.labels),
                    "dashed": list(p.dashed),
                }
                for p in sim.plot_specs()
            ],
            "param_changes": [],
            "rows": 0,
            "t_end": None,
            "metrics": None,
        }
        write_yaml_atomic(self._dir / META_FILE, self.meta)

    @classmethod
    def open(
        cls,
        sim: Simulation,
        name: str,
        *,
        root: str | Path | None = None,
        force: bool = False,
        flush_interval_s: float = 0.5,
        frame_interval_s: float = 0.02,
        authors: Authors | None = None,
    ) -> SessionWriter:
        """Start recording `sim` as session `name`; refuses an existing name unless `force` (the old session is
        replaced once the new one has rows)."""
        path = session_dir(name, root)
        staging = None
        if path.exists():
            if not force:
                raise SessionError(f"session {name!r} already exists in {path.parent}; use --force to overwrite it")
            if not (path / META_FILE).is_file():
                raise SessionError(f"{path} exists and is not a session; refusing to overwrite it")
            staging = Path(tempfile.mkdtemp(prefix=f".{name}{STAGING_MARK}", dir=path.parent))
            staging.chmod(0o755)
        ((staging or path) / CHUNKS_DIR).mkdir(parents=True)
        return cls(sim, path, flush_interval_s=flush_interval_s, frame_interval_s=frame_interval_s, authors=authors,
                   staging=staging)

    @property
    def elapsed_s(self) -> float:
        """Sim time recorded so far (s)."""
        return self.t_seen - self.t_start

    def update(self) -> None:
        """Every `frame_interval_s` of sim time take the new rows and a frame; write a chunk when due."""
        if self.closed:
            return
        t = self.sim.t
        if t < self.t_seen:  # the run was reset: keep what was taken, end the session
            self._finish(True, "reset")
            return
        self.t_seen = t
        frame_due = t - self._last_frame_t >= self.frame_interval_s - 1e-12
        flush_due = (t - self._last_flush_t >= self.flush_interval_s
                     or time.monotonic() - self._last_flush_wall >= self.flush_interval_s)
        if frame_due or flush_due:  # a chunk holds every row up to now, not only up to the last frame
            if not self._take():
                self._finish(True, "reset")
                return
            if frame_due:  # frames keep their own 20 ms cadence, whatever the chunks do
                self._frames.append(self.sim.snapshot())
                self._last_frame_t = t
        if flush_due:
            self.flush()

    def _take(self) -> bool:
        """Buffer the rows recorded since the last take; False (taking nothing) if the run was reset.

        The record is read from the last row already taken, which must still be there unchanged:
        after a reset it is gone or different, even if the new run has caught up in time.
        """
        overlap = self._last_row is not None
        rows = self.sim.record(self._row_next - 1 if overlap else self._row_next)
        if overlap:
            if rows.keys() != self._last_row.keys() or not len(rows.get("t", ())):
                return False
            if not np.array_equal(_row_values(rows), _row_values(self._last_row), equal_nan=True):
                return False
            rows = {k: v[1:] for k, v in rows.items()}
        n = len(rows.get("t", ()))
        if n:
            self._pending.append(rows)
            self._row_next += n
            self._last_row = {k: v[-1:] for k, v in rows.items()}
        return True

    def flush(self) -> None:
        """Write what was taken since the last chunk as a new chunk (and session.yaml if parameters changed)."""
        self._last_flush_wall = time.monotonic()
        self._last_flush_t = self.sim.t
        if self._dir != self.path:  # a staged overwrite stays younger than `leftovers.MIN_AGE_S` while it lives
            os.utime(self._dir)
        first = self._change_next
        changes = self.sim.param_changes()[first:]
        if changes:
            self._change_next += len(changes)
            self.meta["param_changes"] += [self._change(first + i, t, n, v) for i, (t, n, v) in enumerate(changes)]
            write_yaml_atomic(self._dir / META_FILE, self.meta)
        arrays = self._frames.take_arrays()
        if self._pending:
            for key in self._pending[0]:
                arrays[ROW_PREFIX + key] = np.concatenate([np.asarray(p[key]) for p in self._pending])
        if not arrays:
            return
        arrays["row_start"] = np.array(self._rows_written)
        write_npz_atomic(chunk_path(self._dir, self._chunk_index), arrays)
        self._chunk_index += 1
        self._rows_written += sum(len(p["t"]) for p in self._pending)
        self._pending = []
        if self._rows_written and self._dir != self.path:
            self._commit()

    def _commit(self) -> None:
        """Swap the staged recording in for the old session: the old one is moved aside, then removed (a kill
        between the two renames leaves it aside, and the next start puts it back; see `leftovers`)."""
        aside = Path(tempfile.mkdtemp(prefix=f".{self.path.name}{RETIRED_MARK}", dir=self.path.parent))
        if self.path.exists():
            os.rename(self.path, aside)  # onto the empty folder mkdtemp made
        os.rename(self._dir, self.path)
        self._dir = self.path
        shutil.rmtree(aside, ignore_errors=True)

    def _change(self, index: int, t: float, name: str, value: Any) -> dict[str, Any]:
        """One live change as stored: sim time, name, value, and who asked for it when known (`by`)."""
        entry = {"t": float(t), "name": name, "value": plain(value)}
        by = None if self._authors is None else self._authors(index)
        return entry if by is None else {**entry, "by": plain(by)}

    def close(self, complete: bool = True, *, ended_by: str = "close") -> Path:
        """Take the last rows, write them and finish the metadata; returns the session folder.

        A session that recorded no row is removed instead (`discarded`): an empty session is not a record.
        """
        if not self.closed:
            self._finish(complete, ended_by if self._take() else "reset")
            if self._rows_written == 0:
                shutil.rmtree(self._dir, ignore_errors=True)
                self.discarded = True
        return self.path

    def _finish(self, complete: bool, ended_by: str) -> None:
        self.flush()
        self.closed = True
        self.meta.update(
            complete=complete,
            ended_by=ended_by,
            ended_utc=_utc_now(),
            rows=self._rows_written,
            t_end=None if self._last_row is None else float(self._last_row["t"][0]),
            metrics=plain(self.sim.metrics()) if complete and self._rows_written and ended_by != "reset" else None,
        )
        write_yaml_atomic(self._dir / META_FILE, self.meta)

    def __enter__(self) -> SessionWriter:
        return self

    def __exit__(self, exc_type: object, *_: object) -> None:
        self.close(complete=exc_type is None, ended_by="close" if exc_type is None else "error")
