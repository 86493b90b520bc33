"""`--single-operator`: the first operator tab steers, the next watches until the first hands control over."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from cdm_console.console.access import OPERATOR, WAITING, AccessControl
from cdm_console.console.app import ConsoleApp

from .conftest import load_kit, wait_until
from .ws_client import hello, open_raw, press


@pytest.fixture
def single() -> Iterator[ConsoleApp]:
    app = ConsoleApp("pendulum", port=0, kit_loader=load_kit, robots=["pendulum"], apply_interval_s=0.05,
                     start_paused=True,
                     access=AccessControl("127.0.0.1", require_token=True, single_operator=True)).start()
    yield app
    app.stop()


def test_control_is_handed_over_on_request_and_comes_back_when_the_holder_leaves(single: ConsoleApp) -> None:
    link, origin = single.sharing.access.link(OPERATOR), f"http://127.0.0.1:{single.port}"
    panel = single.sharing_panel
    with open_raw(link, origin=origin) as first:
        hello(first)
        wait_until(lambda: len(panel._tabs) == 1)
        (a,) = panel._tabs
        assert single.sharing.role(a) == OPERATOR
        second = open_raw(link, origin=origin)
        hello(second)
        wait_until(lambda: len(panel._tabs) == 2)
        b = max(panel._tabs)
        wait_until(lambda: panel._tabs[b].take is not None)
        assert single.sharing.role(b) == WAITING
        press(second, single.run_panel.buttons, "Start")
        wait_until(lambda: single.sharing.refused[b] >= 1)
        assert single.runtime.paused
        press(second, panel._tabs[b].take)
        wait_until(lambda: panel._tabs[a].answer is not None)
        press(first, panel._tabs[a].answer, "Hand over")
        wait_until(lambda: single.sharing.role(b) == OPERATOR)
        assert single.sharing.role(a) == WAITING
        press(second, single.run_panel.buttons, "Start")
        wait_until(lambda: not single.runtime.paused)
        second.close()
        wait_until(lambda: single.sharing.role(a) == OPERATOR)
    actions = [e.action for e in single.sharing.audit.events()]
    assert f"handed control to client {b}" in actions and "pressed Run: Start" in actions
