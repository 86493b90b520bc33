"""The robot-file schemas are introspectable: every field of every section is listed with its type,
unit(s), range and description, which is what a robot-file reference is generated from; and every
robot's console takes `--robot-file`."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import pytest

from cdm_console.cli import main
from cdm_console.console import app
from cdm_console.model.cdsm.schema import SCHEMA as CDSM
from cdm_console.model.lims.schema import SCHEMA as LIMS
from cdm_console.model.robot_schema import schema_fields
from cdm_console.model.yaml_rules import parse_yaml
from cdm_console.model.zylon.schema import SCHEMA as ZYLON
from cdm_console.registry import KITS, ROBOTS_DIR, get_kit


def _leaf_paths(node: object, prefix: str = "") -> set[str]:
    """Every key path of a shipped robot file, down to its quantities (named entries as <name>)."""
    out: set[str] = set()
    if isinstance(node, dict):
        if "unit" in node:
            return {prefix.rstrip(".")}
        for key, value in node.items():
            out |= {f"{prefix}{key}"} | _leaf_paths(value, f"{prefix}{key}.")
    elif isinstance(node, list) and node and isinstance(node[0], dict):
        for item in node:
            out |= _leaf_paths(item, prefix.rstrip(".") + "[].")
    return out


@pytest.mark.parametrize(("robot", "schema"), [("lims_elbow", LIMS), ("cdsm_3dof", CDSM), ("zylon_6dof", ZYLON)])
def test_every_field_of_the_shipped_file_is_listed(robot: str, schema: type) -> None:
    fields = {f["path"]: f for f in schema_fields(schema)}
    shipped = parse_yaml((ROBOTS_DIR / robot / "robot.yaml").read_text(encoding="utf-8"))
    named = {"controllers", "experiments"} if robot == "lims_elbow" else set()
    for path in _leaf_paths(shipped):
        parts = path.split(".")
        if parts[0] in named and len(parts) > 1:
            parts[1] = "<name>"
        if parts[0] in named and len(parts) > 3:  # set/variants/paper entries: free parameter names
            continue
        key = ".".join(parts)
        if key.endswith("<name>") or ".values." in key or ".set." in key or ".paper." in key:
            continue
        assert key in fields, key
    for entry in fields.values():
        assert entry["type"] and "description" in entry
        if entry["type"].startswith("quantity"):
            assert entry["units"] and entry["range"].startswith((">", ">=")) and "<=" in entry["range"]
    assert "claims[].check" in fields


@pytest.mark.parametrize("robot", sorted(KITS))
def test_serve_takes_a_robot_file_and_refuses_a_broken_one_before_starting(
        robot: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    """`serve --robot-file`: the console's kit of that robot reads the file (the others stay shipped); a broken
    file is one line and exit 2, with no server started."""
    started: list[Any] = []
    monkeypatch.setattr(app, "serve", lambda *args, **kwargs: started.append(kwargs["kit_loader"]))
    folder = Path(shutil.copytree(ROBOTS_DIR / robot, tmp_path / robot))
    path = folder / "robot.yaml"
    assert main(["serve", "--robot", robot, "--robot-file", str(path), "--port", "0"]) == 0
    loader = started.pop()
    assert loader(robot).robot_file == path
    other = next(name for name in sorted(KITS) if name != robot)
    assert loader(other) is get_kit(other)
    broken = folder / "broken.yaml"
    broken.write_text(path.read_text(encoding="utf-8") + "\nzz_unknown: 1\n", encoding="utf-8")
    assert main(["serve", "--robot", robot, "--robot-file", str(broken), "--port", "0"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(broken) in err[0] and "zz_unknown" in err[0], err
    assert not started
