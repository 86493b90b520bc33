"""Broken robot files for every field of every section of the three robots: each one is refused in one
line naming the file and the field, or accepted; never a traceback, a hang or a huge allocation.

Generated from the shipped files: every mapping gets an unknown key, every key is removed, and every
value is replaced by one of a wrong type, a list, NaN, inf, a huge and a negative number (drawn with
a fixed seed, so each field meets a different kind and a failure reproduces). All go through the
schema and the kit's checks (`with_robot_file`, in-process, the tree handed over in memory: YAML
parsing is what the raw-file cases below test); a seeded sample goes through `cdm-console run` as
files on disk.
"""

from __future__ import annotations

import copy
import math
import random
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

from cdm_console.cli import main
from cdm_console.model.cdsm import description as cdsm_description
from cdm_console.model.lims import description as lims_description
from cdm_console.model.robot_file import RobotFileError, validated
from cdm_console.model.yaml_rules import parse_yaml
from cdm_console.model.zylon import description as zylon_description
from cdm_console.registry import KITS, ROBOTS_DIR, get_kit

from .conftest import SEED, assert_one_line

Path_ = tuple[Any, ...]
DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
MUTATIONS: dict[str, Any] = {"wrong type": "abc", "a list": [1, 2], "NaN": math.nan, "inf": math.inf,
                             "huge": 1e300, "negative": -1.0}


def _paths(node: Any, prefix: Path_ = ()) -> Iterator[tuple[Path_, Any]]:
    """Every (path, value) below `node`; a quantity's path is followed into its 'value'."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield (*prefix, key), value
            yield from _paths(value, (*prefix, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield (*prefix, i), value
            yield from _paths(value, (*prefix, i))


def _set(tree: Any, path: Path_, value: Any) -> None:
    for part in path[:-1]:
        tree = tree[part]
    tree[path[-1]] = value


def _delete(tree: Any, path: Path_) -> None:
    for part in path[:-1]:
        tree = tree[part]
    del tree[path[-1]]


def _in_quantity(shipped: Any, path: Path_) -> bool:
    """Whether `path` is a quantity's value (or one item of a per-module value)."""
    cut = path.index("value") if "value" in path else -1
    if cut < 1:
        return False
    node = shipped
    for part in path[:cut]:
        node = node[part]
    return isinstance(node, dict) and "unit" in node


def cases(robot: str) -> list[tuple[str, Any, tuple[str, ...], bool]]:
    """(case id, mutated tree, words of which the refusal must name one, whether it must be refused).

    Must be refused: an unknown key, NaN or inf anywhere, and anything but a negative number (which
    a signed quantity accepts) as a quantity's value, and a removed controller preset value (the robot
    file is its only home: no code default stands in). Other mutations may be fine: a removed optional
    key (a paper value), a negative offset.
    """
    shipped = parse_yaml((ROBOTS_DIR / robot / "robot.yaml").read_text(encoding="utf-8"))
    rng = random.Random(f"{SEED}-{robot}")
    out = []
    for path, value in _paths(shipped):
        where = ".".join(map(str, path))
        # the refusal names the field itself, or (a relation between fields) the section holding it
        named = str(next((p for p in reversed(path) if isinstance(p, str) and p not in ("value", "unit")), path[0]))
        section = ".".join(str(p) for p in path[:-1] if isinstance(p, str))
        named = (named, f"{section}.") if section else (named,)
        if isinstance(path[-1], str):
            tree = copy.deepcopy(shipped)
            _delete(tree, path)
            preset_value = len(path) == 4 and path[0] == "controllers" and path[2] == "values"
            out.append((f"{where} removed", tree, named, preset_value))
        if isinstance(value, dict):
            tree = copy.deepcopy(shipped)
            _set(tree, (*path, "zz_unknown"), 1)
            out.append((f"{where} unknown key", tree, ("zz_unknown",), True))
            continue
        kind = rng.choice(sorted(MUTATIONS))
        bad = 42 if kind == "wrong type" and isinstance(value, str) else MUTATIONS[kind]
        tree = copy.deepcopy(shipped)
        _set(tree, path, bad)
        refuse = kind in ("NaN", "inf") or (_in_quantity(shipped, path) and kind != "negative")
        out.append((f"{where} {kind}", tree, named, refuse))
    tree = copy.deepcopy(shipped)
    tree["zz_unknown"] = {}
    out.append(("top-level unknown key", tree, ("zz_unknown",), True))
    return out


@pytest.fixture(scope="module")
def folders(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A copy of each robot's folder (its URDF beside the file), to write broken robot files into."""
    base = tmp_path_factory.mktemp("robots")
    return {robot: Path(shutil.copytree(ROBOTS_DIR / robot, base / robot)) for robot in sorted(KITS)}


@pytest.fixture
def in_memory(monkeypatch: pytest.MonkeyPatch) -> dict[Path, Any]:
    """Robot files served from memory: path -> parsed tree, validated by the robot's schema as a read file is."""
    trees: dict[Path, Any] = {}
    for module in (lims_description, cdsm_description, zylon_description):
        monkeypatch.setattr(module, "load_validated",
                            lambda path, schema: validated(copy.deepcopy(trees[path]), schema, path))
    return trees


def _load(robot: str, path: Path) -> str:
    """'' when the kit accepts the file, else the refusal; any other exception fails the test."""
    try:
        get_kit(robot).with_robot_file(path)
    except RobotFileError as exc:
        return str(exc)
    return ""


@pytest.mark.parametrize("robot", sorted(KITS))
def test_every_field_broken(robot: str, folders: dict[str, Path], in_memory: dict[Path, Any]) -> None:
    generated = cases(robot)
    assert len(generated) > 150, len(generated)  # every section is covered, not a handful of fields
    for index, (case, tree, named, must_refuse) in enumerate(generated):
        path = folders[robot] / f"case{index}.yaml"
        in_memory[path] = tree
        message = _load(robot, path)
        if message:
            assert_one_line(message, str(path))
            assert any(word in message for word in named), (case, message)
        else:
            assert not must_refuse, f"accepted: {case}"


RAW_CASES = {
    "duplicate key": (b"name: a\nname: b\n", "duplicate key 'name'"),
    "recursive alias": (b"a: &x [*x]\n", "a recursive alias"),
    "alias bomb": (b"a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n" + b"".join(
        b"%s: &%s [%s]\n" % (k, k, b", ".join([b"*" + p] * 10)) for p, k in zip(b"abcd", b"bcde", strict=True)
        for p, k in [(bytes([p]), bytes([k]))]),
        "expands to more than"),
    "not UTF-8": (b"name: \xff\xfe\n", "not UTF-8"),
    "tab indentation": (b"name: a\n\ttitle: b\n", "not valid YAML"),
    "empty": (b"", "expected a mapping"),
    "a list": (b"- 1\n- 2\n", "expected a mapping"),
    "deep nesting": (b"a: " + b"[" * 5000 + b"]" * 5000 + b"\n", "robot.yaml"),
    "unterminated": (b"name: 'a\n", "not valid YAML"),
}


@pytest.mark.parametrize("robot", sorted(KITS))
@pytest.mark.parametrize("case", sorted(RAW_CASES))
def test_unreadable_files(robot: str, case: str, tmp_path: Path) -> None:
    content, expected = RAW_CASES[case]
    path = tmp_path / "robot.yaml"
    path.write_bytes(content)
    message = _load(robot, path)
    assert_one_line(message, str(path), expected)


@pytest.mark.parametrize("robot", sorted(KITS))
def test_a_folder_or_a_missing_file(robot: str, tmp_path: Path) -> None:
    assert_one_line(_load(robot, tmp_path), str(tmp_path), "is a folder")
    assert_one_line(_load(robot, tmp_path / "nope.yaml"), "file not found")


def test_numbers_written_with_exponents_are_numbers(folders: dict[str, Path]) -> None:
    """YAML 1.1 reads 1e300 and 1.0e12 as text; the robot-file loader reads them as numbers (then ranges apply)."""
    assert parse_yaml("a: 1e300\nb: 1.0e12\nc: 1_0\nd: yes\ne: 010\n") == {
        "a": 1e300, "b": 1.0e12, "c": "1_0", "d": "yes", "e": 10}
    path = folders["lims_elbow"] / "exp.yaml"
    text = (ROBOTS_DIR / "lims_elbow" / "robot.yaml").read_text(encoding="utf-8")
    path.write_text(text.replace("duration_s: 18\n", "duration_s: 1.0e+9\n", 1), encoding="utf-8")
    message = _load("lims_elbow", path)
    assert "experiments.exp1.duration_s" in message and "less than or equal to 600" in message


def test_run_and_serve_refuse_a_sample_in_one_line(folders: dict[str, Path],
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    """`cdm-console run` and `serve` on refused files: exit 2, one line on stderr, nothing simulated or served."""
    rng = random.Random(SEED)
    for robot in sorted(KITS):
        sample = rng.sample(cases(robot), 8)
        for index, (case, tree, _, _) in enumerate(sample):
            path = folders[robot] / f"run{index}.yaml"
            path.write_text(yaml.dump(tree, Dumper=DUMPER, sort_keys=False), encoding="utf-8")
            if not _load(robot, path):
                continue  # accepted by the loader: `run` would simulate it, which the loader test covers
            for command in ("run", "serve"):
                assert main([command, "--robot", robot, "--robot-file", str(path)]) == 2, (command, case)
                captured = capsys.readouterr()
                assert "simulated" not in captured.out and "serving" not in captured.out, case
                assert_one_line(captured.err, str(path))


@pytest.mark.parametrize("robot", ["lims_elbow", "cdsm_3dof"])
@pytest.mark.parametrize(("urdf", "expected"), [
    (b"<robot name='x'><link", "not valid XML at line 1"),
    (b"<robot name='x'><link name='a'/></robot>", "expected a joint named"),
    (b"<notarobot/>", "expected a <robot name=...> element"),
    (b"\xff\xfe", "not UTF-8"),
])
def test_broken_urdfs_are_one_line(robot: str, urdf: bytes, expected: str, tmp_path: Path,
                                   capsys: pytest.CaptureFixture[str]) -> None:
    folder = Path(shutil.copytree(ROBOTS_DIR / robot, tmp_path / robot))
    path = folder / "robot.yaml"
    (folder / parse_yaml(path.read_text(encoding="utf-8"))["urdf"]).write_bytes(urdf)
    assert main(["run", "--robot", robot, "--robot-file", str(path)]) == 2
    assert_one_line(capsys.readouterr().err, str(path), "urdf:", expected)
