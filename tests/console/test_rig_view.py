"""While a calibration moves its rig, the 3D view and the live plots show the rig; afterwards the live run again."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from cdm_console.console.app import ConsoleApp
from cdm_console.console.calibrate_tab import PROCEDURES
from cdm_console.console.rig_view import BACK, SHOWING
from cdm_console.sim.simulation import Snapshot

from .conftest import wait_until
from .ws_client import watching


@pytest.fixture
def lims() -> Iterator[ConsoleApp]:
    app = ConsoleApp("lims_elbow", port=0, start_paused=True).start()
    with watching(app):  # a tab: the console draws for open tabs only
        yield app
    app.stop()


def test_the_slow_motion_test_is_drawn_then_the_live_run_again(lims: ConsoleApp) -> None:
    tab, rig = lims.calibrate, lims.rig_view
    assert tab is not None and rig is not None and lims.scene is not None
    wait_until(lambda: lims.charts.plots is not None)
    live_charts = lims.charts.plots
    drawn: list[Snapshot] = []
    original = lims.scene.draw
    lims.scene.draw = lambda snapshot, target: (drawn.append(snapshot), original(snapshot, target))
    tab.real_time.value = False
    tab.start(PROCEDURES[0])
    with tab._lock:
        assert tab.procedure is not None
        tab.procedure.advance()  # into the first slow motion test: the worker moves the rig
        moving = tab.procedure.current.motion.sim
    wait_until(lambda: rig.following == id(moving) and SHOWING in lims.header.notice)
    wait_until(lambda: lims.charts.plots is not live_charts and lims.charts.plots.specs == moving.plot_specs())
    wait_until(lambda: len(rig.history) > 3 and lims.charts.plots.handles[0].data[0].size > 3)
    live_t = lims.runtime.status().t  # the live run is paused: its frames stand at this time
    wait_until(lambda: drawn and drawn[-1].t > live_t + 0.1)  # the scene follows the rig's clock
    with tab._lock:
        tab.procedure.abort()
    wait_until(lambda: rig.following is None and BACK in lims.header.notice)
    wait_until(lambda: drawn[-1].t == lims.runtime.frame.t)  # the live run's frame is drawn again
    wait_until(lambda: lims.charts.plots.specs == lims.runtime.sim.plot_specs()
               and lims.charts.plots.handles[0].data[0][-1] <= live_t + 1e-9)
