"""The on-disk layout of a session, and the two atomic writes it is built from.

    <root>/<name>/session.yaml      metadata (YAML): robot, controller, experiment, calibration,
                                    seed, package version, every parameter value at the start,
                                    every live change (t, name, value), `complete`, metrics
    <root>/<name>/chunks/NNNNNN.npz one chunk per flush, numbered from 000000:
        row_start                   index of the chunk's first row within the session
        row.<column>                control-rate columns: 't', 'reference.*', 'measurement.*',
                                    'command.*', 'truth.*', 'status.*' (one entry per tick)
        frame.t                     times of the rendered frames (about 50 Hz) in this chunk
        frame.joint.<urdf joint>    joint angles (rad), to pose the robot in replay
        frame.signal.<name>         the console's scalar signals (`Snapshot.signals`)
        frame.cable.<name>.points   (frames, points, 3) routing polyline, world frame, m (NaN-padded)
        frame.cable.<name>.tension  tension (N); frame.cable.<name>.limits: (low, high) N per frame
        frame.tip                   (frames, 3) drag-handle position, NaN where absent
        frame.extras                per frame, JSON text: alarms, gauges, obstacles, tip load, drag force

Why .npz chunks: numpy reads and writes them with no extra dependency (Parquet would need
pyarrow), each chunk is self-describing, and a chunk is written to a temporary name and renamed
into place, so a reader never sees half a chunk. A killed recorder leaves a valid prefix: every
chunk flushed before the kill, and `session.yaml` with `complete: false`.
"""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import ConfigDict, Field

from cdm_console.model.robot_file import load_yaml
from cdm_console.model.robot_schema import Section, validate
from cdm_console.sessions.store import SessionError

#: Version of this layout, stored in session.yaml.
FORMAT_VERSION = 1
#: Sub-folder holding the chunks.
CHUNKS_DIR = "chunks"
ROW_PREFIX = "row."
FRAME_PREFIX = "frame."


def chunk_path(session_path: Path, index: int) -> Path:
    """Path of chunk number `index` of a session."""
    return session_path / CHUNKS_DIR / f"{index:06d}.npz"


def chunk_paths(session_path: Path) -> list[Path]:
    """Every finished chunk of a session, in order (temporary files are ignored)."""
    folder = session_path / CHUNKS_DIR
    return sorted(folder.glob("[0-9]*.npz")) if folder.is_dir() else []


def write_npz_atomic(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """Write `arrays` as an .npz that appears under `path` only once it is complete.

    Built in memory and written in one call (zipfile's seeks on a real file cost 10x more);
    uncompressed, as zlib would make chunks about a third smaller but cost 6x the write time,
    and the console writes under the runtime's lock.
    """
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_bytes(buffer.getbuffer())
    os.replace(tmp, path)


def write_yaml_atomic(path: Path, data: dict[str, Any]) -> None:
    """Write `data` as YAML that appears under `path` only once it is complete."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True), encoding="utf-8")
    os.replace(tmp, path)


def plain(value: Any) -> Any:
    """`value` with numpy scalars and arrays turned into Python numbers and lists (for YAML/JSON)."""
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


class PlotSpecEntry(Section):
    """One live plot as stored (`Simulation.plot_specs`)."""

    title: str
    signals: list[str]
    unit: str
    labels: list[str]
    dashed: list[str] = Field(default_factory=list)


class ParamChange(Section):
    """One live parameter change as stored: sim time, name, value, and who asked for it when known."""

    t: float
    name: str
    value: Any
    by: dict[str, Any] | None = None


class SessionMeta(Section):
    """What session.yaml must hold for the readers (replay, export, compare, report); the run's own
    metadata (`Simulation.metadata`, different per robot) is kept beside it as written."""

    model_config = ConfigDict(**{**Section.model_config, "extra": "allow"})
    format: int
    name: str
    robot: str
    controller: str
    experiment: str
    created_utc: str
    complete: bool
    ended_by: str | None
    control_dt: float = Field(gt=0)
    t_start: float
    plot_specs: list[PlotSpecEntry]
    param_changes: list[ParamChange]
    rows: int = Field(ge=0)
    params: dict[str, Any] = Field(default_factory=dict)
    column_units: dict[str, str] | None = None
    metrics: dict[str, Any] | None = None


def read_meta(path: Path) -> dict[str, Any]:
    """Read session.yaml with the robot-file YAML rules and check it against `SessionMeta`; a `SessionError`
    naming the file and field otherwise."""
    return validate(load_yaml(path, SessionError), SessionMeta, path, SessionError)
