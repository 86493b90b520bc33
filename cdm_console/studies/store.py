"""Where studies live: `<sessions root>/studies/<name>/` with `spec.yaml` and `rows.parquet`.

Rows are flat columns: `run`, `status`, `reason`, `wall_s`, `cpu_s`, `worker` (and `session`, the
run's recorded session in the study's `sessions/` folder, when the study records them), then `param.<name>` for every
parameter of the run, `metric.<name>` for every scalar metric and `cond.<eq>` for each paper's
sufficient condition. Parquet (pyarrow) so that pandas (`read_parquet`) and polars read it as it is;
the file is rewritten atomically as rows arrive, so an interrupted study keeps what finished.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from cdm_console.model.robot_file import load_yaml
from cdm_console.studies import studies_root
from cdm_console.studies.spec import StudyError, StudySpec, check_name, spec_from_dict

if TYPE_CHECKING:
    import pyarrow as pa

SPEC_FILE = "spec.yaml"
ROWS_FILE = "rows.parquet"
#: The study's recorded sessions (one per run, on request): a sessions root of their own, so that
#: `CDM_CONSOLE_SESSIONS=<study folder>/sessions cdm-console sessions ...` lists, replays and exports them.
SESSIONS_DIR = "sessions"


def study_dir(name: str, root: str | Path | None = None) -> Path:
    """The folder of study `name` (validated), whether or not it exists."""
    return studies_root(root) / check_name(name)


def existing_study_dir(name: str, root: str | Path | None = None) -> Path:
    """The folder of a stored study, or StudyError naming it."""
    path = study_dir(name, root)
    if not (path / SPEC_FILE).is_file():
        raise StudyError(f"no study named {name!r} in {studies_root(root)}")
    return path


def study_names(root: str | Path | None = None) -> list[str]:
    """Every stored study, sorted."""
    base = studies_root(root)
    return sorted(p.name for p in base.iterdir() if (p / SPEC_FILE).is_file()) if base.is_dir() else []


def save_spec(spec: StudySpec, root: str | Path | None = None) -> Path:
    """Write spec.yaml (creating the folder); returns the folder."""
    path = study_dir(spec.name, root)
    path.mkdir(parents=True, exist_ok=True)
    _atomic_write(path / SPEC_FILE, yaml.safe_dump(spec.to_dict(), sort_keys=False).encode())
    return path


def load_spec(name: str, root: str | Path | None = None) -> StudySpec:
    """The stored spec of study `name`."""
    path = existing_study_dir(name, root) / SPEC_FILE
    return spec_from_dict(load_yaml(path, StudyError), str(path))


def flatten(run: int, row: dict[str, Any]) -> dict[str, Any]:
    """One evaluated row as flat columns."""
    flat = {"run": run, "status": row["status"], "reason": row["reason"], "wall_s": float(row["wall_s"]),
            "cpu_s": float(row.get("cpu_s", 0.0)), "worker": row["worker"]}
    for prefix, key in (("param", "params"), ("metric", "metrics"), ("cond", "conditions")):
        flat.update({f"{prefix}.{k}": v for k, v in row.get(key, {}).items()})
    return flat


def save_run_session(name: str, run: int, zipped: bytes, root: str | Path | None = None) -> str:
    """Unpack a run's recorded session (zipped by the worker) into the study's sessions folder; its name."""
    import io
    import zipfile

    from cdm_console.studies.evaluate import session_name

    session = session_name(run)
    folder = study_dir(name, root) / SESSIONS_DIR / session
    shutil.rmtree(folder, ignore_errors=True)
    with zipfile.ZipFile(io.BytesIO(zipped)) as archive:
        archive.extractall(folder)  # zipfile drops absolute paths and '..' from member names
    return session


def save_rows(name: str, rows: list[dict[str, Any]], root: str | Path | None = None) -> Path:
    """Write every row (flat, sorted by run) as rows.parquet, atomically."""
    import pyarrow as pa  # pyarrow: only where rows are stored (not to list the commands)
    import pyarrow.parquet as pq

    path = study_dir(name, root) / ROWS_FILE
    ordered = sorted(rows, key=lambda r: r["run"])
    columns: dict[str, None] = {}
    for r in ordered:
        columns.update(dict.fromkeys(r))
    table = pa.table({c: _column([r.get(c) for r in ordered]) for c in columns})
    tmp = path.with_suffix(".tmp")
    pq.write_table(table, tmp)
    os.replace(tmp, path)
    return path


def _column(values: list[Any]) -> pa.Array:
    """An Arrow column; mixed numbers become floats, anything else mixed becomes text."""
    import pyarrow as pa

    try:
        return pa.array(values)
    except (pa.ArrowInvalid, pa.ArrowTypeError):
        return pa.array([None if v is None else str(v) for v in values])


def load_rows(name: str, root: str | Path | None = None) -> list[dict[str, Any]]:
    """Every stored row of study `name` (flat dicts, by run); empty if none finished yet."""
    path = existing_study_dir(name, root) / ROWS_FILE
    if not path.is_file():
        return []
    import pyarrow.parquet as pq

    return pq.read_table(path).to_pylist()


def remove_study(name: str, root: str | Path | None = None) -> Path:
    """Delete a stored study's folder; returns the path removed."""
    path = existing_study_dir(name, root)
    shutil.rmtree(path)
    return path


def _atomic_write(path: Path, data: bytes) -> None:
    tmp = path.with_suffix(".tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)
