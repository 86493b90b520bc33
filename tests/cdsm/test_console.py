"""The CDSM in the console (server side): routed cables, reference ghost, plots and grouped gains."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator

import pytest
from console.ws_client import watching

from cdm_console.console.app import ConsoleApp


def _wait(condition: Callable[[], object], timeout_s: float = 20.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline, "condition not reached in time"
        time.sleep(0.02)


@pytest.fixture
def app() -> Iterator[ConsoleApp]:
    console = ConsoleApp("cdsm_3dof", port=0, apply_interval_s=0.05, start_paused=True, controller="theorem2").start()
    with watching(console):  # a tab: the console draws for open tabs only
        yield console
    console.stop()


def test_console_shows_the_arm_cables_ghost_and_the_theorem2_plots(app: ConsoleApp) -> None:
    for _ in range(100):
        app.runtime.step_once()
    _wait(lambda: app.scene is not None and app.scene.frames_drawn > 0 and app.charts.plots is not None)
    _wait(lambda: app.scene._ghost.visible)
    assert len(app.charts.plots.handles) == 5  # joint errors, tensions + bounds, path error, |pi~|, varsigma
    snap = app.runtime.sim.snapshot()
    assert len(snap.cables) == 6 and all(len(c.points_world_m) == 6 for c in snap.cables)
