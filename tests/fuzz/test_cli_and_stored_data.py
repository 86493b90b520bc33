"""The hostile user's second pass, kept: odd command-line arguments and corrupted stored sessions.

Each is refused in one line (exit 2) before anything runs, or works; never a traceback, a hang in a
server thread, a huge allocation or a flag silently ignored. Corruptions of session.yaml are generated
from a recorded session with a fixed seed (every top-level field removed or given a wrong type).
"""

from __future__ import annotations

import copy
import random
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from sessions.conftest import run_recorded  # tests/sessions (tests/ is on the path)

from cdm_console.cli import main
from cdm_console.model.yaml_rules import parse_yaml

from .conftest import SEED, assert_one_line

REFUSED = [
    (["serve", "--port", "-5"], "--port"), (["serve", "--port", "99999"], "--port"),
    (["serve", "--host", "not a host"], "--host"),
    (["run", "--experiment", "all", "--save", "x"], "--save"), (["run", "--force"], "--force"),
    (["run", "--table"], "--table"), (["run", "--experiment", "all", "--set", "tau_m=3"], "--set"),
    (["run", "--robot-file", "/dev/zero"], "not a regular file"),
    (["params", "--robot", "cdsm_3dof", "--robot-file", "/dev/null"], "not a regular file"),
    (["study", "grid", "--name", "s", "--vary", "tau_m=1:2:1000000000"], "COUNT 1000000000"),
    (["study", "grid", "--name", "s", "--vary", "tau_m=1:2:1000", "--vary", "kbar=1:100:1000"], "cells"),
    (["study", "mc", "--name", "m", "--draws", "1000000000000"], "draws"),
    (["study", "tune", "--name", "t", "--gain", "A=1:2", "--budget", "100000000000", "--objective", "mae_deg"],
     "budget"),
    (["study", "run", "/dev/null"], "not a regular file"),
    (["sessions", "export", "good", "--format", "csv", "--out", "OUT/x.csv", "--from", "nan"], "--from"),
    (["sessions", "export", "good", "--format", "csv", "--out", "OUT/x.csv", "--from", "1e308"], "no rows between"),
]


@pytest.fixture
def good(sessions_root: Path) -> Path:
    """A short recorded session 'good' under the sessions root; returns its folder."""
    run_recorded("good", sessions_root, duration_s=0.1)
    return sessions_root / "good"


@pytest.mark.parametrize(("argv", "named"), REFUSED, ids=[" ".join(a)[:60] for a, _ in REFUSED])
def test_refused_in_one_line_before_anything_runs(argv: list[str], named: str, good: Path, tmp_path: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    try:
        code = main([a.replace("OUT", str(tmp_path)) for a in argv])
    except SystemExit as exc:  # argparse's refusal
        code = exc.code
    assert code == 2
    captured = capsys.readouterr()
    assert "simulated" not in captured.out
    assert_one_line(captured.err, named)


def _corruptions(meta: dict) -> list[tuple[str, dict]]:
    """Every top-level field of session.yaml removed, and given a wrong type (seeded choice)."""
    rng = random.Random(SEED)
    out = []
    for key in meta:
        removed = copy.deepcopy(meta)
        del removed[key]
        out.append((f"{key} removed", removed))
        wrong = copy.deepcopy(meta)
        wrong[key] = rng.choice(["abc", [1, 2], {"x": 1}, -1.5, None, float("nan")])
        out.append((f"{key} = {wrong[key]!r}", wrong))
    return out


def _one_line_or_works(argv: list[str], case: str, capsys: pytest.CaptureFixture[str]) -> int:
    """Run a command: it works (0) or refuses in one line (2), never a traceback; returns its exit code."""
    code = main(argv)
    err = capsys.readouterr().err
    assert "Traceback" not in err and "internal error" not in err, (case, argv, err)
    if code != 0:
        assert code == 2 and len(err.strip().splitlines()) == 1, (case, argv, err)
    return code


def test_corrupted_session_yaml_is_one_line_everywhere(good: Path, sessions_root: Path, tmp_path: Path,
                                                       capsys: pytest.CaptureFixture[str]) -> None:
    """show of a corrupted session is a one-line reason or a normal result (and then compare, export and report
    work too), never a traceback; `sessions list` names each unreadable one in a line and lists the others."""
    meta = parse_yaml((good / "session.yaml").read_text(encoding="utf-8"))
    cases = _corruptions(meta)
    assert len(cases) > 30
    readable = []
    for index, (case, broken) in enumerate(cases):
        name = f"bad{index}"
        folder = sessions_root / name
        folder.mkdir()
        (folder / "chunks").symlink_to(good / "chunks")
        (folder / "session.yaml").write_text(yaml.safe_dump({**broken, "name": name} if "name" in broken else broken))
        if _one_line_or_works(["sessions", "show", name], case, capsys) == 0:
            readable.append((case, name))
    # a corruption the schema lets through (a field it does not read) must not break the other readers; the
    # HTML report draws figures, so a seeded sample (one report)
    sample = random.Random(SEED).sample(readable, min(3, len(readable)))
    for index, (case, name) in enumerate(sample):
        argvs = [["sessions", "compare", "good", name],
                 ["sessions", "export", name, "--format", "csv", "--out", str(tmp_path / f"{name}.csv")]]
        for argv in argvs + ([["sessions", "report", name, "--out", str(tmp_path / "report")]] if not index else []):
            assert _one_line_or_works(argv, case, capsys) == 0, (case, argv)
    assert main(["sessions", "list"]) == 0
    captured = capsys.readouterr()
    assert "good" in captured.out
    for line in captured.err.strip().splitlines():
        assert "is unreadable" in line and "session.yaml" in line, line


def test_a_reader_that_leaves_the_pipe_early_ends_the_run_quietly() -> None:
    """`cdm-console run --json | head -c 100`: the pipe closes before the metrics are written."""
    command = "import sys; from cdm_console.cli import main; sys.exit(main(['run', '--json']))"
    process = subprocess.Popen([sys.executable, "-c", command], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True)
    process.stdout.close()  # nothing is written before the run ends, so the first write finds no reader
    stderr = process.stderr.read()
    assert process.wait(timeout=300) == 141, stderr
    assert "Broken pipe" not in stderr and "internal error" not in stderr and "Traceback" not in stderr
