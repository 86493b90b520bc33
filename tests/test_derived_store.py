"""The store of what runs derive: a hit gives the identified arrays bit for bit and the validated robot file
exactly, any change of what the derivation reads derives again, a broken model or file is refused with or
without a store, and a broken or unwritable store only costs a derivation."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from cdm_console.model import derived_store, robot_file
from cdm_console.model.cdsm.description import load_description
from cdm_console.model.cdsm.dynamics import identified_arm
from cdm_console.model.lims.description import load_lims_description
from cdm_console.model.lims.dynamics import ElbowDynamics
from cdm_console.model.robot_file import RobotFileError, load_validated, load_yaml, validated
from cdm_console.resources import ROBOTS_DIR

LIMS_FILE = ROBOTS_DIR / "lims_elbow" / "robot.yaml"


@pytest.fixture
def store(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """An empty store for this test."""
    folder = tmp_path / "store"
    monkeypatch.setenv(derived_store.CACHE_ENV, str(folder))
    return folder


def _series_arrays(dynamics: ElbowDynamics) -> list[np.ndarray]:
    s = dynamics.series
    return [part for fit in (s.inertia, s.gravity, s.coriolis, s.tip_x, s.tip_z) for part in (fit.a, fit.b)]


def _no_identification(*_: object) -> dict[str, np.ndarray]:
    raise AssertionError("identified again although the store holds this model")


def test_a_hit_loads_the_identified_series_bit_for_bit(store: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    description = load_lims_description(LIMS_FILE)
    identified = ElbowDynamics(description, 0.3)
    first = _series_arrays(identified)
    gravity = identified.stored_gravity(0.2)
    assert gravity == identified.gravity(0.2)  # Pinocchio's own value, not the series'
    assert len(list(store.glob("lims-elbow*.npz"))) == 2
    monkeypatch.setattr(ElbowDynamics, "_identify_series", _no_identification)
    monkeypatch.setattr(ElbowDynamics, "gravity", _no_identification)
    loaded = ElbowDynamics(description, 0.3)
    assert all(np.array_equal(a, b) for a, b in zip(first, _series_arrays(loaded), strict=True))
    assert loaded.stored_gravity(0.2) == gravity
    assert "model" not in vars(loaded)  # no Pinocchio model was built


def test_another_load_or_urdf_identifies_again(store: Path, tmp_path: Path) -> None:
    description = load_lims_description(LIMS_FILE)
    for load_kg in (0.0, 0.7):
        _series_arrays(ElbowDynamics(description, load_kg))
    copy = tmp_path / "lims"
    shutil.copytree(ROBOTS_DIR / "lims_elbow", copy)
    urdf = next(copy.glob("*.urdf"))
    urdf.write_text(urdf.read_text() + "\n<!-- the same robot, other bytes -->\n")
    _series_arrays(ElbowDynamics(load_lims_description(copy / "robot.yaml"), 0.0))
    assert len(list(store.glob("lims-elbow-*.npz"))) == 3


def test_a_robot_file_that_disagrees_with_its_urdf_is_refused_after_a_hit(store: Path, tmp_path: Path) -> None:
    copy = tmp_path / "lims"
    shutil.copytree(ROBOTS_DIR / "lims_elbow", copy)
    ElbowDynamics(load_lims_description(copy / "robot.yaml")).stored_gravity(0.1)
    path = copy / "robot.yaml"
    path.write_text(path.read_text().replace("com_distance: {value: 94,", "com_distance: {value: 95,"))
    with pytest.raises(RobotFileError, match=r"link\.com_distance: .*disagrees with the URDF"):
        ElbowDynamics(load_lims_description(path)).stored_gravity(0.1)
    assert len(list(store.glob("lims-elbow*.npz"))) == 1  # the refused model left nothing


def test_a_broken_entry_is_identified_again_and_replaced(store: Path) -> None:
    description = load_lims_description(LIMS_FILE)
    first = _series_arrays(ElbowDynamics(description))
    (entry,) = store.glob("lims-elbow-*.npz")
    for garbage in (b"", b"PK\x03\x04 not a zip", b"\x93NUMPY garbage"):
        entry.write_bytes(garbage)
        again = _series_arrays(ElbowDynamics(description))
        assert all(np.array_equal(a, b) for a, b in zip(first, again, strict=True))
        assert entry.stat().st_size > 1000


def test_an_unwritable_store_costs_only_the_identification(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    blocker = tmp_path / "a file, not a folder"
    blocker.write_text("")
    monkeypatch.setenv(derived_store.CACHE_ENV, str(blocker / "store"))
    rigid_body, links = identified_arm(load_description())
    assert rigid_body.shape == links.shape == (13,)
    assert list(tmp_path.iterdir()) == [blocker]


def test_the_cdsm_arm_from_the_store_equals_the_identification(store: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    description = load_description()
    identified = identified_arm(description)
    monkeypatch.setattr("cdm_console.model.cdsm.dynamics.build_model", _no_identification)
    loaded = identified_arm(description)
    assert all(np.array_equal(a, b) for a, b in zip(identified, loaded, strict=True))


def test_the_digest_covers_every_module_the_model_package_imports() -> None:
    """A change to code the identification runs must change the entry's name (`SOURCES`)."""
    covered = {path.resolve() for path in derived_store._source_files()}
    package = derived_store.PACKAGE_DIR
    for source in sorted((package / "model").rglob("*.py")):
        for module in re.findall(r"^\s*from (cdm_console[.\w]*) import", source.read_text(), flags=re.M):
            parts = module.split(".")[1:]
            candidates = [package.joinpath(*parts).with_suffix(".py"), package.joinpath(*parts, "__init__.py")]
            assert any(c.resolve() in covered for c in candidates if c.exists()), f"{source.name} imports {module}"


SCHEMAS = {"lims_elbow": "cdm_console.model.lims.schema:SCHEMA", "cdsm_3dof": "cdm_console.model.cdsm.schema:SCHEMA",
           "zylon_6dof": "cdm_console.model.zylon.schema:SCHEMA"}


def _refuse_to_validate(*_: object) -> None:
    raise AssertionError("validated again although the store holds this file")


@pytest.mark.parametrize("robot", sorted(SCHEMAS))
def test_a_stored_robot_file_is_the_fresh_validation_exactly(robot: str, store: Path,
                                                              monkeypatch: pytest.MonkeyPatch) -> None:
    """repr tells 1 from 1.0 and a tuple from a list, and writes every float so that it reads back exactly."""
    path = ROBOTS_DIR / robot / "robot.yaml"
    fresh = validated(load_yaml(path), SCHEMAS[robot], path)
    first = load_validated(path, SCHEMAS[robot])
    monkeypatch.setattr(robot_file, "_validated_now", _refuse_to_validate)
    assert repr(load_validated(path, SCHEMAS[robot])) == repr(first) == repr(fresh)


def test_an_edited_robot_file_is_validated_again_and_a_refused_one_on_every_read(store: Path, tmp_path: Path) -> None:
    copy = tmp_path / "lims"
    shutil.copytree(ROBOTS_DIR / "lims_elbow", copy)
    path, schema = copy / "robot.yaml", SCHEMAS["lims_elbow"]
    shipped = path.read_text()
    assert load_validated(path, schema)["link"]["mass"] == 1.07
    path.write_text(shipped.replace("mass: {value: 1.07, unit: kg", "mass: {value: 1.2, unit: kg"))
    assert load_validated(path, schema)["link"]["mass"] == 1.2
    path.write_text(shipped.replace("mass: {value: 1.07, unit: kg", "mass: {value: -1.07, unit: kg"))
    for _ in range(2):
        with pytest.raises(RobotFileError, match=r"robot\.yaml: link\.mass: must be > 0"):
            load_validated(path, schema)
    assert len(list(store.glob("robot-file-*.npz"))) == 2  # the refused file left nothing


def test_a_broken_robot_file_entry_is_validated_again(store: Path) -> None:
    path = ROBOTS_DIR / "cdsm_3dof" / "robot.yaml"
    first = load_validated(path, SCHEMAS["cdsm_3dof"])
    (entry,) = store.glob("robot-file-*.npz")
    for garbage in (b"", b"PK\x03\x04 not a zip"):
        entry.write_bytes(garbage)
        assert repr(load_validated(path, SCHEMAS["cdsm_3dof"])) == repr(first)
        assert entry.stat().st_size > 1000


WARM_RUN = textwrap.dedent("""
    import contextlib, io, json, sys
    from cdm_console.cli import main
    with contextlib.redirect_stdout(io.StringIO()):
        code = main(["run", "--robot", sys.argv[1], "--json"])
    print(json.dumps({"code": code, "loaded": sorted(m for m in ("pinocchio", "pydantic", "viser", "cdm_planar_arm")
                                                     if m in sys.modules)}))
""")


@pytest.mark.parametrize(("robot", "still_needed"), [("lims_elbow", []), ("cdsm_3dof", []),
                                                     ("zylon_6dof", ["pinocchio"])])
def test_a_headless_run_of_a_stored_model_imports_no_pinocchio_nor_pydantic(robot: str, still_needed: list[str],
                                                                            store: Path) -> None:
    """Structural, not timed: Pinocchio and pydantic are most of what a run would import beyond numpy. Zylon's
    Lyapunov monitor evaluates its energies with live Pinocchio at every tick."""
    env = {**os.environ, derived_store.CACHE_ENV: str(store)}
    runs = [subprocess.run([sys.executable, "-c", WARM_RUN, robot], capture_output=True, text=True, env=env,
                           timeout=300) for _ in range(2)]
    first, second = (json.loads(run.stdout.splitlines()[-1]) for run in runs)
    assert first["code"] == second["code"] == 0, runs[0].stderr
    assert {"pinocchio", "pydantic"} <= set(first["loaded"])  # the first run identified and validated
    assert second["loaded"] == still_needed, runs[1].stderr
