"""`cdm-console bench`'s target lines say met / NOT met from the figures it measured; the recorder's views."""

from __future__ import annotations

import json
import os
import py_compile
from pathlib import Path

import numpy as np
import pytest

from cdm_console.bench import command
from cdm_console.bench.command import stale_bytecode, target_lines
from cdm_console.sim.recorder import Recorder


def _line(lines: list[str], start: str) -> str:
    return next(line for line in lines if line.startswith(start))


def test_each_target_is_judged_on_its_own_figure() -> None:
    reference = {"stdout": json.dumps({"loop_cpu_s": 1.8}), "wall_s": 1.0}
    processes = {"help": {"wall_s": 0.2, "cpu_s": 0.1, "rss_mb": 40.0},
                 "lims_elbow": {"wall_s": 0.6, "cpu_s": 0.45, "rss_mb": 150.0, "first_work_s": 0.25},
                 "zylon_6dof": {"wall_s": 4.5, "cpu_s": 3.0, "rss_mb": 170.0, "first_work_s": 0.35}}
    lines = target_lines({"lims_elbow": 200.0, "cdsm_3dof": 30.0}, (18.0, 0.2, 0.1), reference, processes)
    assert _line(lines, "lims_elbow default run loop").endswith(": met")
    assert _line(lines, "cdsm_3dof default run loop").endswith("NOT met")
    assert _line(lines, "LIMS Exp 1 loop / reference loop").endswith(": met")  # 18x >= 6x
    assert _line(lines, "cdm-console --help wall").endswith(": met")
    assert _line(lines, "LIMS Exp 1 process wall, s").endswith("NOT met")
    assert _line(lines, "LIMS Exp 1 process CPU").endswith(": met")
    assert _line(lines, "Zylon 450 s process wall").endswith("NOT met")
    assert _line(lines, "lims_elbow process peak RSS").endswith(": met")
    assert _line(lines, "zylon_6dof process peak RSS").endswith("NOT met")
    assert _line(lines, "lims_elbow run --json to its first work").endswith(": met")
    assert _line(lines, "zylon_6dof run --json to its first work").endswith("NOT met")
    assert not any(line.startswith(("help process peak RSS", "help run")) for line in lines)


def test_a_whole_process_figure_is_the_median_of_its_samples(monkeypatch: pytest.MonkeyPatch) -> None:
    """Median wall, CPU and first work; the largest peak memory; a failed sample's exit code is not hidden."""
    samples = iter([{"wall_s": 0.5, "cpu_s": 0.4, "first_work_s": 0.30, "rss_mb": 50.0, "rc": 0, "stdout": "a"},
                    {"wall_s": 0.3, "cpu_s": 0.6, "first_work_s": 0.20, "rss_mb": 52.0, "rc": 1, "stdout": "b"},
                    {"wall_s": 0.4, "cpu_s": 0.5, "first_work_s": 0.25, "rss_mb": 51.0, "rc": 0, "stdout": "c"}])
    monkeypatch.setattr(command, "_one_process", lambda module, *argv: next(samples))
    monkeypatch.setattr(command, "PROCESS_SAMPLES", 3)
    figure = command._process("cdm_console.cli", "run", "--json")
    assert (figure["wall_s"], figure["cpu_s"], figure["first_work_s"], figure["rss_mb"]) == (0.4, 0.5, 0.25, 52.0)
    assert figure["first_work_range_s"] == (0.20, 0.30)
    assert (figure["rc"], figure["stdout"]) == (1, "b")


def test_recorder_views_are_the_rows_without_a_copy() -> None:
    recorder = Recorder(("t", "x"), capacity=2)
    for k in range(3):
        recorder.append([0.1 * k, float(k * k)])
    views = recorder.views()
    assert np.array_equal(views["x"], [0.0, 1.0, 4.0]) and np.array_equal(views["t"], recorder.rows()["t"])
    assert np.shares_memory(views["x"], recorder.data)


def test_bench_names_modules_without_cached_bytecode(tmp_path: Path) -> None:
    """A source with no .pyc, or one edited after its .pyc, is reported; a freshly compiled one is not."""
    source = tmp_path / "module.py"
    source.write_text("X = 1\n")
    assert stale_bytecode([source]) == [source]
    py_compile.compile(str(source))
    assert stale_bytecode([source]) == []
    later = source.stat().st_mtime + 10
    os.utime(source, (later, later))
    assert stale_bytecode([source]) == [source]
