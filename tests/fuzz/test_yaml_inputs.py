"""The other YAML inputs go through the robot-file rules and a schema: a robot's uncertainty.yaml, a study
spec file (and a stored spec.yaml) and a saved calibration's calibration.yaml and active.yaml. Each broken
one is refused in one line naming the file and the field; YAML 1.2 numbers (1e3) are numbers."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

import pytest

from cdm_console.calibration import store as calibrations
from cdm_console.calibration.fkin_fit import CalibrationError
from cdm_console.cli import main
from cdm_console.kits.lims_elbow import LimsKit
from cdm_console.registry import ROBOTS_DIR
from cdm_console.studies.spec import StudyError
from cdm_console.studies.uncertainty import load_uncertainty

from .conftest import assert_one_line

CAL_ID = "20261215T000000Z-fkin"
BASES = {
    "uncertainty": 'source: "s"\ndraw:\n  k_true: {distribution: uniform_about_default, fraction: 0.2, source: "s"}\n',
    "spec": "name: s\nkind: grid\nrobot: lims_elbow\naxes: {tau_m: [2, 4]}\n",
    "calibration": (f"id: {CAL_ID}\nrobot: lims_elbow\ncreated_utc: '2026-12-15T00:00:00+00:00'\nprocedure: fkin\n"
                    "parent: null\noffset_rad: 0.0\noffset_mm: 0.0\n"),
    "active": f"active: {CAL_ID}\nhistory: [{CAL_ID}]\n",
}
#: case -> (kind -> (old, new) applied to the base, or None: append `new`), what the refusal names.
CASES: dict[str, tuple[dict[str, tuple[str | None, str]], str]] = {
    "duplicate key": ({"uncertainty": (None, "source: again\n"), "spec": (None, "name: again\n"),
                       "calibration": (None, "procedure: again\n"), "active": (None, "active: null\n")},
                      "duplicate key"),
    "not UTF-8": ({kind: (None, "# \udcff\n") for kind in BASES}, "not UTF-8"),
    "unknown key": ({kind: (None, "zz_unknown: 1\n") for kind in BASES}, "zz_unknown"),
    "wrong type": ({"uncertainty": ("fraction: 0.2", "fraction: abc"), "spec": (None, "seed: abc\n"),
                    "calibration": ("offset_rad: 0.0", "offset_rad: [1]"), "active": ("history: [", "history: [[1], ")},
                   "fraction|seed|offset_rad|history"),
    "missing field": ({"uncertainty": ('source: "s"\n', ""), "spec": ("kind: grid\n", ""),
                       "calibration": ("procedure: fkin\n", ""), "active": ("active: ", "zz: ")},
                      "source|kind|procedure|active"),
    "a list": ({kind: (BASES[kind], "- 1\n") for kind in BASES}, "expected a mapping"),
    "wrong distribution numbers": ({"uncertainty": ("fraction: 0.2", "low: 1, high: 0")}, "fraction|low|high"),
    "recursive alias": ({kind: (None, "zz: &x [*x]\n") for kind in BASES}, "recursive alias"),
}


def _write(path: Path, kind: str, change: tuple[str | None, str]) -> None:
    old, new = change
    text = BASES[kind] + new if old is None else BASES[kind].replace(old, new, 1)
    path.write_bytes(text.encode("utf-8", "surrogateescape"))


@pytest.fixture
def loaders(tmp_path: Path, sessions_root: Path) -> dict[str, tuple[Path, Callable[[], object]]]:
    """kind -> (where its file goes, what reads it)."""
    folder = Path(shutil.copytree(ROBOTS_DIR / "lims_elbow", tmp_path / "robot"))
    cal = sessions_root / "calibrations" / "lims_elbow"
    (cal / CAL_ID).mkdir(parents=True)
    return {
        "uncertainty": (folder / "uncertainty.yaml", lambda: load_uncertainty(LimsKit(folder / "robot.yaml"))),
        "spec": (tmp_path / "spec.yaml", None),
        "calibration": (cal / CAL_ID / "calibration.yaml", lambda: calibrations.load("lims_elbow", CAL_ID)),
        "active": (cal / "active.yaml", lambda: calibrations.active_id("lims_elbow")),
    }


def _refusal(kind: str, path: Path, read: Callable[[], object] | None, capsys: pytest.CaptureFixture[str]) -> str:
    if read is None:  # a spec file: through `cdm-console study run`, refused before a cluster starts
        assert main(["study", "run", str(path), "--quiet"]) == 2
        return capsys.readouterr().err.removeprefix("cdm-console: error: ")
    with pytest.raises((StudyError, CalibrationError)) as info:
        read()
    return str(info.value)


@pytest.mark.parametrize("case", sorted(CASES))
def test_broken_inputs_are_one_line_naming_file_and_field(case: str, loaders: dict, sessions_root: Path,
                                                          capsys: pytest.CaptureFixture[str]) -> None:
    changes, named = CASES[case]
    if "active" in changes:  # the calibration it names must exist for active.yaml to be read at all
        _write(loaders["calibration"][0], "calibration", (None, ""))
    for kind, change in changes.items():
        path, read = loaders[kind]
        _write(path, kind, change)
        message = _refusal(kind, path, read, capsys)
        assert_one_line(message, str(path))
        assert any(word in message for word in named.split("|")), (kind, message)
        path.unlink()


def test_the_valid_bases_load_and_numbers_are_yaml_1_2(loaders: dict) -> None:
    for kind in ("uncertainty", "calibration", "active"):
        path, _ = loaders[kind]
        _write(path, kind, ("offset_mm: 0.0", "offset_mm: 1e3") if kind == "calibration" else ("", ""))
    assert load_uncertainty(LimsKit(loaders["uncertainty"][0].parent / "robot.yaml")).drawn[0].args == (0.2,)
    assert calibrations.load("lims_elbow", CAL_ID).summary["offset_mm"] == 1000.0  # YAML 1.1 read it as text
    assert calibrations.active_id("lims_elbow") == CAL_ID
