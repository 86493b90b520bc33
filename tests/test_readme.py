"""The README's two set-up commands are the ones the project actually supports."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _commands() -> list[str]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## Set up", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```(?:bash|sh)\n(.+?)\n```", section, flags=re.S)


def test_readme_has_exactly_two_setup_commands() -> None:
    commands = _commands()
    assert len(commands) == 2, commands
    run, test = commands
    assert run.strip().endswith("cdm-console")  # starts the console on its default (LIMS elbow, running)
    assert "chromium" in test and "[test]" in test and test.strip().endswith("pytest")
    examples = sorted(p.parent.name for p in (ROOT / "examples").glob("*/pyproject.toml"))
    assert examples and all(f"-e examples/{name}" in test for name in examples)  # CI installs every example


def test_ci_runs_the_readme_test_command_and_nothing_else() -> None:
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8").strip().splitlines()
    assert ci[-1] == _commands()[1].strip()
