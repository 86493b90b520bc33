"""The robot-file reference (docs/robot-files.md), generated from the robots' schemas.

Every field a robot's `SCHEMA` declares (`schema_fields`) is listed with what it expects (type;
for a quantity its dimension, accepted units and range) and the shipped robot file's value and
source, which say what it means; entries by name appear as `<name>`, list items as `[]`. A test
keeps the document current:

    python -m cdm_console.model.schema_doc > docs/robot-files.md
"""

from __future__ import annotations

import importlib
from typing import Any

from cdm_console.model.robot_file import load_yaml
from cdm_console.model.robot_schema import schema_fields
from cdm_console.resources import ROBOTS_DIR

#: Shipped robot -> the module of its robot-file schema.
SCHEMAS = {
    "lims_elbow": "cdm_console.model.lims.schema",
    "cdsm_3dof": "cdm_console.model.cdsm.schema",
    "zylon_6dof": "cdm_console.model.zylon.schema",
}

HEADER = """# Robot-file reference

Generated from the robots' schemas by `python -m cdm_console.model.schema_doc > docs/robot-files.md`;
`tests/test_docs.py` fails when it is out of date. A robot file is `robots/<name>/robot.yaml`.
A physical number is written `{value: 31, unit: mm, source: "Appendix"}` and converted to SI on
load; *expects* gives the type, or the dimension, the accepted units and the range (in SI); *shipped*
is the value in the shipped file, whose `source` says where it comes from and so what it means.
`<name>` stands for any entry of a mapping by name, `[]` for any item of a list. Unknown, missing
and duplicate keys, values out of range and broken relations between fields (listed with each
section's checks in its schema) are refused with one line naming the file, the field and what was
expected.
"""


def _shipped(data: Any, path: str) -> Any:
    """The shipped file's entry at `path` (None where the path is a template: `<name>`, `[]`)."""
    for part in path.split("."):
        if not isinstance(data, dict) or part not in data:
            return None
        data = data[part]
    return data


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _expects(field: dict[str, Any]) -> str:
    """What the field accepts, in words: a quantity's units and range, another field's type and bounds."""
    if field["type"].startswith("quantity"):
        value = "value: [numbers]" if field["type"] == "quantity list" else "value"
        text = f"{{{value}, unit: {' or '.join(field['units'])}, source}} ({field['dimension']} {field['range']})"
    else:
        text = field["type"] + (f", {field['range']}" if field["range"] else "")
    return text + ("" if field["required"] else " (optional)")


def _row(field: dict[str, Any], value: Any) -> str:
    if field["type"].startswith("quantity") and isinstance(value, dict):
        shipped = f"{value.get('value')} {value.get('unit')}"
        source = str(value.get("source", "")) + (f" ({value['note']})" if value.get("note") else "")
        meaning = "; ".join(part for part in (field["description"], source) if part)
    elif isinstance(value, (dict, list)):
        shipped, meaning = f"{type(value).__name__} of {len(value)}", field["description"]
    else:
        shipped, meaning = ("-" if value is None else str(value)), field["description"]
    return f"| `{field['path']}` | {_cell(_expects(field))} | {_cell(shipped)} | {_cell(meaning)} |"


def render() -> str:
    """The whole reference, as Markdown."""
    parts = [HEADER]
    for robot, module in SCHEMAS.items():
        schema = importlib.import_module(module).SCHEMA
        parts.append(f"\n## `{robot}` (`robots/{robot}/robot.yaml`, schema `{module}`)\n")
        data = load_yaml(ROBOTS_DIR / robot / "robot.yaml")
        parts.append("| field | expects | shipped | source / meaning |\n| --- | --- | --- | --- |")
        parts.extend(_row(field, _shipped(data, field["path"])) for field in schema_fields(schema))
    return "\n".join(parts) + "\n"


if __name__ == "__main__":
    print(render(), end="")
