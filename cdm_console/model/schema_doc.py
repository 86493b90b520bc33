"""The robot-file reference (docs/robot-files.md), generated from the loaders' schemas.

Every field a loader's `SCHEMA` declares is listed with what it expects (dimension, accepted
units, sign) and the shipped robot file's value and source, which say what it means. A robot
whose loader declares no schema yet is named as such. A test keeps the document current:

    python -m cdm_console.model.schema_doc > docs/robot-files.md
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator, Mapping
from typing import Any

from cdm_console.model.robot_file import Quantity, Scalar, expectation, load_yaml
from cdm_console.resources import ROBOTS_DIR

#: Shipped robot -> the module of its robot-file loader.
LOADERS = {
    "lims_elbow": "cdm_console.model.lims.description",
    "cdsm_3dof": "cdm_console.model.cdsm.description",
    "zylon_6dof": "cdm_console.model.zylon.description",
}

HEADER = """# Robot-file reference

Generated from the loaders' schemas by `python -m cdm_console.model.schema_doc > docs/robot-files.md`;
`tests/test_docs.py` fails when it is out of date. A robot file is `robots/<name>/robot.yaml`.
A physical number is written `{value: 31, unit: mm, source: "Appendix"}` and converted to SI on
load; *expects* gives the dimension, the accepted units and the sign; *shipped* is the value in the
shipped file, whose `source` says where it comes from and so what it means. Unknown and missing keys
are refused with one line naming the file, the field and what was expected.
"""


def _fields(schema: Mapping[str, Any], prefix: str = "") -> Iterator[tuple[str, Any]]:
    for key, spec in schema.items():
        if isinstance(spec, (Quantity, Scalar)):
            yield f"{prefix}{key}", spec
        else:
            yield from _fields(spec, f"{prefix}{key}.")


def _shipped(data: Any, path: str) -> Any:
    for part in path.split("."):
        if not isinstance(data, dict) or part not in data:
            return None
        data = data[part]
    return data


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _row(path: str, spec: Any, value: Any) -> str:
    optional = " (optional)" if getattr(spec, "optional", False) else ""
    expects = expectation(spec) + optional
    if isinstance(spec, Quantity) and isinstance(value, dict):
        shipped = f"{value.get('value')} {value.get('unit')}"
        meaning = str(value.get("source", "")) + (f" ({value['note']})" if value.get("note") else "")
    elif isinstance(value, (dict, list)):
        shipped, meaning = f"{type(value).__name__} of {len(value)}", ""
    else:
        shipped, meaning = ("-" if value is None else str(value)), ""
    return f"| `{path}` | {_cell(expects)} | {_cell(shipped)} | {_cell(meaning)} |"


def render() -> str:
    """The whole reference, as Markdown."""
    parts = [HEADER]
    for robot, module in LOADERS.items():
        schema = getattr(importlib.import_module(module), "SCHEMA", None)
        parts.append(f"\n## `{robot}` (`robots/{robot}/robot.yaml`, loaded by `{module}`)\n")
        if schema is None:
            parts.append("Its loader declares no schema yet: the loader checks its fields in code.\n")
            continue
        data = load_yaml(ROBOTS_DIR / robot / "robot.yaml")
        parts.append("| field | expects | shipped | source / meaning |\n| --- | --- | --- | --- |")
        parts.extend(_row(path, spec, _shipped(data, path)) for path, spec in _fields(schema))
    return "\n".join(parts) + "\n"


if __name__ == "__main__":
    print(render(), end="")
