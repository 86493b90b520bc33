"""`study list|show|export|rm|report|plot` on studies whose rows were made in-process (no cluster needed)."""

from __future__ import annotations

import re
import shutil
from collections.abc import Iterator
from pathlib import Path

import pyarrow.csv as pacsv
import pyarrow.parquet as pq
import pytest

from cdm_console.cli import main
from cdm_console.studies import store
from cdm_console.studies.engine import run_base
from cdm_console.studies.evaluate import evaluate
from cdm_console.studies.points import planned_points
from cdm_console.studies.spec import Axis, Constraint, StudySpec, Tuning, validated
from cdm_console.studies.tune import tune

CONSTRAINTS = (Constraint.parse("tau_exceed_s == 0"),)


def _rows(spec: StudySpec, points: list) -> dict:
    return {run: store.flatten(run, evaluate(run_base(spec), values))
            for run, values in points}


@pytest.fixture(scope="module")
def module_root(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A sessions root for the whole module, set as $CDM_CONSOLE_SESSIONS."""
    with pytest.MonkeyPatch.context() as patch:
        path = tmp_path_factory.mktemp("sessions")
        patch.setenv("CDM_CONSOLE_SESSIONS", str(path))
        yield path


@pytest.fixture(scope="module")
def studies(module_root: Path) -> dict[str, StudySpec]:
    """A 2 x 2 grid (one diverging column), a 2-draw Monte-Carlo study and a 3-run tuning, stored."""
    made = {
        "grid": validated(StudySpec("g", "grid", "lims_elbow", "exp2", "proposed", constraints=CONSTRAINTS,
                                    axes=(Axis("K2", (0.0, 1.06)), Axis("tau_m", (3.0, 5.0))))),
        "mc": validated(StudySpec("m", "mc", "lims_elbow", "exp2", "proposed", draws=2, seed=1)),
        "tune": validated(StudySpec("t", "tune", "lims_elbow", "exp2", "proposed", objective="mae_deg",
                                    constraints=CONSTRAINTS, tuning=Tuning({"A": (300.0, 1500.0)}, 3, 2))),
    }
    for spec in made.values():
        store.save_spec(spec)
        if spec.kind == "tune":
            rows: dict = {}
            tune(spec, lambda points, spec=spec, rows=rows: rows.update(_rows(spec, points)), rows)
        else:
            rows = _rows(spec, planned_points(spec))
        store.save_rows(spec.name, list(rows.values()))
    return made


def test_list_show_rm(studies: dict, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["study", "list"]) == 0
    listed = capsys.readouterr().out.splitlines()
    assert [line.split()[0] for line in listed] == ["g", "m", "t"]
    assert "4 rows" in listed[0] and "3 rows" in listed[1]
    assert main(["study", "show", "g"]) == 0
    shown = capsys.readouterr().out
    assert "stable (finished without divergence): 2/4 (50 %)" in shown
    assert re.search(r"best mae_deg = [0-9.e-]+ at run [13]: K2 = 1.06, tau_m = [35]", shown)
    shutil.copytree(store.study_dir("m"), store.study_dir("m2"))
    assert main(["study", "rm", "m2"]) == 0
    assert store.study_names() == ["g", "m", "t"]


def test_export_csv_and_parquet(studies: dict, tmp_path: Path) -> None:
    assert main(["study", "export", "g", "--out", str(tmp_path / "g.csv")]) == 0
    table = pacsv.read_csv(tmp_path / "g.csv")
    assert table.num_rows == 4 and {"run", "status", "reason", "param.K2", "metric.mae_deg", "cond.(19)"} <= set(
        table.column_names)
    assert main(["study", "export", "g", "--format", "parquet", "--out", str(tmp_path / "g.parquet")]) == 0
    assert pq.read_table(tmp_path / "g.parquet").column("status").to_pylist() == ["diverged", "diverged", "ok", "ok"]


@pytest.mark.parametrize("kind", ["grid", "mc", "tune"])
def test_report_has_its_figures_and_tables(kind: str, studies: dict) -> None:
    spec = studies[kind]
    assert main(["study", "report", spec.name]) == 0
    page = (store.study_dir(spec.name) / "report.html").read_text()
    assert page.count("data:image/png;base64,") >= 1
    assert "Best 10 runs within constraints" in page and "Failed runs" in page
    if kind == "grid":
        assert "diverged at t =" in page  # the failing runs are listed with their reason


def test_plot_overlays_monte_carlo_studies(studies: dict, tmp_path: Path, capsys) -> None:
    out = tmp_path / "mc.png"
    assert main(["study", "plot", "m", "--out", str(out)]) == 0
    assert out.stat().st_size > 1000
    assert main(["study", "plot", "m", "g", "--metric", "mae_deg", "--out", str(out)]) == 2
    assert "need Monte-Carlo studies" in capsys.readouterr().err
    assert main(["study", "plot", "m", "--metric", "mae_deg", "--metric", "tau_hat_max_nm", "--out", str(out)]) == 0
