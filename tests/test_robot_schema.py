"""The robot-file schemas are introspectable: every field of every section is listed with its type,
unit(s), range and description, which is what a robot-file reference is generated from."""

from __future__ import annotations

import pytest

from cdm_console.model.cdsm.description import SCHEMA as CDSM
from cdm_console.model.lims.description import SCHEMA as LIMS
from cdm_console.model.robot_file import parse_yaml, schema_fields
from cdm_console.model.zylon.description import SCHEMA as ZYLON
from cdm_console.registry import ROBOTS_DIR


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
