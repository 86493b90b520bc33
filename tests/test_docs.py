"""docs/ is current: the plug-in guide's files are the example's, the robot-file reference is the schemas'."""

from __future__ import annotations

import re
from pathlib import Path

from cdm_console.model.schema_doc import render

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def test_every_file_block_of_the_plugin_guide_is_that_file_verbatim() -> None:
    text = (DOCS / "plugins.md").read_text(encoding="utf-8")
    blocks = re.findall(r"<!-- file: (\S+) -->\n```\w*\n(.*?)```\n", text, flags=re.S)
    assert {path for path, _ in blocks} >= {"examples/lims-computed-torque/pyproject.toml",
                                             "examples/lims-computed-torque/src/cdm_computed_torque/controller.py"}
    for path, body in blocks:
        assert body == (ROOT / path).read_text(encoding="utf-8"), f"docs/plugins.md: the block of {path} is stale"


def test_the_robot_file_reference_is_generated_from_the_current_schemas() -> None:
    assert (DOCS / "robot-files.md").read_text(encoding="utf-8") == render(), (
        "docs/robot-files.md is stale: python -m cdm_console.model.schema_doc > docs/robot-files.md")


def test_the_reference_lists_every_schema_field() -> None:
    text = render()
    for field in ("geometry.rho", "plant_truth.motor_offset", "tensions.t_min", "rates.plant_step"):
        assert f"| `{field}` |" in text


def test_the_readme_and_docs_link_only_inside_the_repository() -> None:
    for path in (ROOT / "README.md", *DOCS.glob("*.md")):
        text = path.read_text(encoding="utf-8")
        assert "../shared" not in text and "DESIGN.md" not in text, path
        links = [link for link in re.findall(r"\]\(([^)#]+)\)", text) if not link.startswith("http")]
        for link in links if path.parent == DOCS else [link for link in links if link.startswith("docs/")]:
            assert (path.parent / link).exists(), f"{path.name}: broken link {link}"
