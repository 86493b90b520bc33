"""Parameter-change marks: a full-height spike at each change's time, the other lines untouched."""

from __future__ import annotations

import numpy as np

from cdm_console.console.app import ConsoleApp
from cdm_console.console.change_marks import NO_CHANGES, with_marks

from .conftest import wait_until


def test_a_change_inside_the_window_is_a_spike_at_its_time() -> None:
    t = np.array([0.0, 0.1, 0.2, 0.3])
    y = np.array([1.0, 2.0, 3.0, 4.0])
    (mt, my, mark), text = with_marks((t, y), [(0.15, "K2", 0.0), (9.0, "K2", 1.0)])
    assert list(mt) == [0.0, 0.1, 0.15, 0.15, 0.15, 0.2, 0.3]  # still sorted: uPlot's x must be
    assert list(my) == [1.0, 2.0, 2.0, 2.0, 2.0, 3.0, 4.0]  # the line repeats its sample: unchanged
    assert list(mark) == [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    assert text == "K₂ — cable-loop velocity gain → 0 at 0.15 s"  # the change outside the window is not named
    assert with_marks((t, y), [])[1] == NO_CHANGES


def test_the_live_charts_mark_a_gain_change(app: ConsoleApp) -> None:
    assert app.tune.widgets is not None and app.charts.plots is not None
    for _ in range(20):
        app.runtime.step_once()
    app.tune.widgets.handles["kp"].value = 80.0
    wait_until(lambda: app.runtime.sim is not None and app.runtime.sim._queued)
    for _ in range(20):
        app.runtime.step_once()

    def marked() -> bool:
        handle = app.charts.plots.handles[0] if app.charts.plots else None
        return handle is not None and handle.data[-1].max() == 1.0 and "→ 80 at" in handle.series[-1]["label"]

    wait_until(marked)
