"""Every shipped robot appears in the console through the kit interfaces alone, with no console code of its own."""

from __future__ import annotations

import numpy as np
import pytest

from cdm_console.console.app import ConsoleApp
from cdm_console.console.runtime import Runtime
from cdm_console.registry import get_kit, robot_names

from .conftest import wait_until
from .ws_client import watching


@pytest.mark.parametrize("robot", robot_names())
def test_robot_runs_in_the_console(robot: str) -> None:
    kit = get_kit(robot)
    app = ConsoleApp(robot, port=0, start_paused=True).start()
    try:
        sim = app.runtime.sim
        assert sim is not None and app.tune.widgets is not None and app.charts.plots is not None
        declared = kit.declared_params(kit.default_experiment, kit.default_controller)
        assert set(app.tune.widgets.handles) == {p.name for p in declared}
        assert len(app.charts.plots.handles) == len(sim.plot_specs())
        for _ in range(20):
            app.runtime.step_once()
        assert not app.runtime.status().fault
        with watching(app):  # the console draws for open tabs
            wait_until(lambda: app.scene is not None and app.scene.frames_drawn >= 1)  # the stepped frame, for the tab
            # the render thread collects the stepped samples into the charts on one of its next frames
            wait_until(lambda: app.charts.plots.handles[0].data[0].size >= 2)
        assert len(app.presets._buttons) == sum(len(kit.variants(e) or [{}]) for e in kit.experiments)
        # The tabs follow the robot: the LIMS-only wizard and the stick hint only where they apply.
        assert app.calibrate is not None
        lims = robot == "lims_elbow"
        assert app.calibrate._wizard.visible == lims and app.calibrate.elsewhere_md.visible == (not lims)
        assert ("stick" in app._disturb.content) == ("stick_enabled" in sim.params.declarations)
    finally:
        app.stop()


@pytest.mark.parametrize("robot", robot_names())
def test_the_warm_up_tick_leaves_no_trace_in_the_run(robot: str) -> None:
    kit = get_kit(robot)
    fresh = kit.build(kit.default_experiment, kit.default_controller)
    runtime = Runtime()
    runtime.load(robot)
    loaded = runtime.sim
    assert loaded is not None
    for _ in range(50):
        fresh.step()
        loaded.step()
    a, b = fresh.record(), loaded.record()
    assert a.keys() == b.keys() and all(np.array_equal(a[c], b[c], equal_nan=True) for c in a)
