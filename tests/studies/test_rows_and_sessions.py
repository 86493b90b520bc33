"""A study's stored rows as others read them: pandas and polars read rows.parquet directly, and a study
that records sessions (`--save-sessions`) keeps one per run that the sessions commands open, with the
same metrics as its row. Runs are made in-process through the engine's recorder (no cluster needed)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import polars as pl
import pytest

from cdm_console.sessions.session import load_session
from cdm_console.studies import store
from cdm_console.studies.engine import Recorder, run_base
from cdm_console.studies.evaluate import evaluate, session_name
from cdm_console.studies.spec import Axis, StudySpec, validated

#: LIMS Exp 2 (6 s) at K2 = 0 (its cable loop diverges within 0.3 s) and at the paper's K2.
SPEC = StudySpec("rec", "grid", "lims_elbow", "exp2", "proposed", axes=(Axis("K2", (0.0, 1.06)),), sessions=True)


@pytest.fixture(scope="module")
def study(tmp_path_factory: pytest.TempPathFactory) -> tuple[StudySpec, Path, list[dict]]:
    """The two-run study, its runs recorded, stored in a private sessions root."""
    root = tmp_path_factory.mktemp("sessions")
    spec = validated(SPEC)
    store.save_spec(spec, root)
    recorder = Recorder(spec, {}, 2, root, None)
    base = run_base(spec)
    for run, k2 in enumerate((0.0, 1.06)):
        recorder.add(run, evaluate(base, {"K2": k2}, run))
    recorder.flush()
    return spec, root, store.load_rows(spec.name, root)


def test_pandas_and_polars_read_the_rows_directly(study: tuple[StudySpec, Path, list[dict]]) -> None:
    spec, root, rows = study
    path = store.study_dir(spec.name, root) / store.ROWS_FILE
    frames = {"pandas": pd.read_parquet(path).to_dict("records"), "polars": pl.read_parquet(path).to_dicts()}
    for reader, read in frames.items():
        assert len(read) == 2, reader
        assert [r["status"] for r in read] == ["diverged", "ok"], reader
        for got, stored in zip(read, rows, strict=True):
            assert got["param.K2"] == stored["param.K2"] and got["metric.mae_deg"] == stored["metric.mae_deg"]
            assert set(got) == set(stored), reader


def test_each_run_keeps_its_session_with_its_row_metrics(study: tuple[StudySpec, Path, list[dict]]) -> None:
    spec, root, rows = study
    unrecorded = evaluate(run_base(validated(StudySpec(**{**SPEC.__dict__, "sessions": False}))), {"K2": 1.06})
    for row in rows:
        assert row["session"] == session_name(row["run"])
        session = load_session(row["session"], store.study_dir(spec.name, root) / store.SESSIONS_DIR)
        assert session.complete and session.params["K2"] == row["param.K2"] and session.meta["metrics"]
        for name, value in session.meta["metrics"].items():
            if isinstance(value, float):
                assert row[f"metric.{name}"] == pytest.approx(value, rel=1e-12, abs=1e-12, nan_ok=True), name
    finished = rows[1]
    assert finished["status"] == "ok" and rows[0]["status"] == "diverged"
    assert load_session(finished["session"], store.study_dir(spec.name, root) / "sessions").duration_s == \
        pytest.approx(6.0, abs=0.01)
    # recording steps tick by tick, yet gives the metrics of the unrecorded run exactly
    assert {k.removeprefix("metric."): v for k, v in finished.items() if k.startswith("metric.")} == \
        unrecorded["metrics"]
