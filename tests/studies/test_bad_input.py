"""Bad study input is one line on stderr, exit code 2, and nothing written."""

from __future__ import annotations

from pathlib import Path

import pytest

from cdm_console.cli import main

BASE = ["study", "grid", "--name", "s", "--experiment", "exp2", "--quiet"]


@pytest.mark.parametrize(("argv", "expected"), [
    ([*BASE, "--vary", "nope=1:2:3"], "unknown parameter 'nope'"),
    ([*BASE, "--vary", "tau_m=2:8:0"], "empty range"),
    ([*BASE, "--vary", "tau_m=,"], "empty range"),
    ([*BASE, "--vary", "tau_m=2:80:3"], "out of range"),
    ([*BASE, "--vary", "tau_m=2:8"], "START:STOP:COUNT"),
    ([*BASE, "--vary", "tau_m=2:8:3", "--set", "kbar=0"], "base.kbar"),
    (["study", "grid", "--name", "c", "--robot", "cdsm_3dof", "--set", "T_min=400", "--set", "T_max=300",
      "--vary", "K_r=1,2"], "base: T_min = 400 N, T_max = 300 N: expected T_min < T_max"),
    (["study", "grid", "--name", "a/b", "--vary", "tau_m=2:8:3"], "invalid study name 'a/b'"),
    (["study", "grid", "--name", "a..b", "--vary", "tau_m=2:8:3"], "invalid study name 'a..b'"),
    (["study", "tune", "--name", "t", "--gain", "A=100:2000", "--budget", "0", "--objective", "mae_deg"],
     "budget: expected at least 1 run, got 0"),
    (["study", "tune", "--name", "t", "--gain", "A=100:100", "--budget", "5", "--objective", "mae_deg"],
     "empty range"),
    (["study", "tune", "--name", "t", "--gain", "A=100:2000", "--budget", "5"], "objective"),
    (["study", "mc", "--name", "m", "--draws", "0"], "draws: expected at least 1"),
    ([*BASE, "--vary", "tau_m=2:8:3", "--constraint", "mae_deg ~ 3"], "constraint 'mae_deg ~ 3'"),
    ([*BASE, "--vary", "tau_m=2:8:3", "--scheduler", "tcp://127.0.0.1:9"], "cannot reach a Dask scheduler"),
    ([*BASE, "--vary", "tau_m=2:8:3", "--calibration", "latest"], "no calibration saved for lims_elbow"),
    ([*BASE, "--vary", "tau_m=2:8:3", "--calibration", "nope"], "calibration: 'nope' cannot be used"),
])
def test_refused_in_one_line_and_nothing_written(argv: list[str], expected: str, root: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert expected in err
    assert err.count("\n") == 1 and err.startswith("cdm-console: error: ")
    assert not (root / "studies").exists() or not any((root / "studies").iterdir())


def test_unknown_study_is_one_line(root: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for command in ("show", "rm", "report", "resume"):
        assert main(["study", command, "missing"]) == 2
        assert capsys.readouterr().err.strip() == f"cdm-console: error: no study named 'missing' in {root / 'studies'}"


def test_yaml_spec_with_unknown_field(tmp_path: Path, root: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text("name: s\nkind: grid\nrobot: lims_elbow\naxis: {tau_m: '2:8:3'}\n")
    assert main(["study", "run", str(spec)]) == 2
    assert f"{spec}: unknown key 'axis'" in capsys.readouterr().err
