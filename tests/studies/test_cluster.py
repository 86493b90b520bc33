"""The engine on real Dask clusters: a LocalCluster of 2 workers, one of 1, and `dask scheduler` + `dask worker`
processes on localhost through `--scheduler`. The same study gives identical rows on all three."""

from __future__ import annotations

import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from distributed import Client

from cdm_console.cli import main
from cdm_console.studies import store
from cdm_console.studies.cluster import dask_client
from cdm_console.studies.engine import run_study
from cdm_console.studies.spec import validated

from .conftest import TINY_GRID, results

#: Seconds a condition (workers up, scheduler file written) may take on a loaded 2-core machine.
START_TIMEOUT_S = 180


@pytest.fixture(scope="module")
def local_root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A sessions root holding the tiny grid run on a LocalCluster of 2 workers, through the command line."""
    root = tmp_path_factory.mktemp("local")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("CDM_CONSOLE_SESSIONS", str(root))
        assert main([*TINY_GRID, "--name", "tiny", "--workers", "2"]) == 0
    return root


@pytest.fixture(scope="module")
def local_rows(local_root: Path) -> list[dict]:
    """The rows of that study."""
    return store.load_rows("tiny", local_root)


def test_failing_run_is_a_row_with_its_reason(local_rows: list[dict]) -> None:
    assert [r["run"] for r in local_rows] == [0, 1, 2, 3]
    by_k2 = {(r["param.K2"], r["param.tau_m"]): r for r in local_rows}
    for tau_m in (3.0, 5.0):
        diverged, ok = by_k2[(0.0, tau_m)], by_k2[(1.06, tau_m)]
        assert diverged["status"] == "diverged" and "diverged at t =" in diverged["reason"]
        assert ok["status"] == "ok" and ok["reason"] == "" and ok["metric.mae_deg"] > 0
    assert {r["worker"] for r in local_rows} <= {"0", "1"}
    assert all(r["cond.(19)"] for r in local_rows)  # kbar 46 > k 30 N/mm


def test_same_rows_with_one_worker(local_rows: list[dict], root: Path) -> None:
    assert main([*TINY_GRID, "--name", "tiny", "--workers", "1"]) == 0
    assert results(store.load_rows("tiny")) == results(local_rows)


def test_resume_runs_only_the_missing_rows(local_root: Path, local_rows: list[dict], root: Path) -> None:
    shutil.copytree(store.study_dir("tiny", local_root), store.study_dir("tiny"))
    store.save_rows("tiny", [r for r in local_rows if r["run"] != 2])  # as if interrupted before run 2 ended
    spec = store.load_spec("tiny")
    arrived: list[int] = []
    with dask_client(workers=1) as client:
        rows = run_study(validated(spec), client, on_row=lambda row, done, total: arrived.append(row["run"]))
    assert arrived == [2]
    assert results(rows) == results(local_rows)


@pytest.fixture(scope="module")
def scheduler(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """`dask scheduler` and `dask worker --nworkers 2` as separate processes on localhost; yields the address."""
    folder = tmp_path_factory.mktemp("dask")
    file = folder / "scheduler.json"
    dask = str(Path(sys.executable).parent / "dask")
    procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                               "--scheduler-file", str(file)], cwd=folder, stderr=subprocess.DEVNULL)]
    try:
        with Client(scheduler_file=str(file), timeout=f"{START_TIMEOUT_S}s") as client:
            procs.append(subprocess.Popen([dask, "worker", "--scheduler-file", str(file), "--nworkers", "2",
                                           "--nthreads", "1", "--no-dashboard"], cwd=folder,
                                          stderr=subprocess.DEVNULL))
            client.wait_for_workers(2, timeout=START_TIMEOUT_S)
            yield client.scheduler.address
    finally:
        for proc in reversed(procs):
            proc.terminate()
            proc.wait(timeout=60)


def test_scheduler_processes_give_identical_rows(scheduler: str, local_rows: list[dict], root: Path) -> None:
    """...recording each run's session on the worker processes and shipping it back, without moving a metric."""
    assert main([*TINY_GRID, "--name", "tiny", "--scheduler", scheduler, "--save-sessions"]) == 0
    rows = store.load_rows("tiny")
    assert results(rows) == results(local_rows)
    sessions = store.study_dir("tiny") / store.SESSIONS_DIR
    assert sorted(p.name for p in sessions.iterdir()) == sorted(r["session"] for r in rows) == \
        [f"run-{run:05d}" for run in range(4)]
