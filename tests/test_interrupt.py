"""A Ctrl-C that no command handles (during start-up, or in a headless run) is one line and exit 130."""

from __future__ import annotations

import pytest

from cdm_console import cli


def _interrupt(*_: object) -> None:
    raise KeyboardInterrupt


@pytest.mark.parametrize("where", ["check_plugins", "clean_leftovers"])
def test_ctrl_c_is_one_line(where: str, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(cli, where, _interrupt)
    assert cli.main(["run", "--robot", "lims_elbow", "--json"]) == 130
    captured = capsys.readouterr()
    assert captured.err == "cdm-console: interrupted\n" and captured.out == ""
