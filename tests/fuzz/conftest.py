"""Shared pieces of the fuzz suite: seeds, and a check that a refusal is one line with no traceback."""

from __future__ import annotations

from pathlib import Path

import pytest

#: Every generator in this folder is seeded, so a failure reproduces with the same cases.
SEED = 20261215


def assert_one_line(text: str, *must_contain: str) -> None:
    """A refusal is one line, names what it must, and is not a traceback."""
    lines = text.strip().splitlines()
    assert len(lines) == 1, text
    assert "Traceback" not in text, text
    for part in must_contain:
        assert part in lines[0], (part, lines[0])


@pytest.fixture
def sessions_root(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """An empty sessions root for the CLI."""
    path = tmp_path / "sessions"
    monkeypatch.setenv("CDM_CONSOLE_SESSIONS", str(path))
    return path
