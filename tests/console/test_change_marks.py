"""Parameter-change marks: a full-height spike at each change's time, the other lines untouched."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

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


@pytest.mark.usefixtures("tab")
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
        return handle is not None and handle.data[-1].max() == 1.0 and "→ 80 at" in app.charts.newest_change.content

    wait_until(marked)


def test_a_replay_marks_the_change_recorded_in_its_session(app: ConsoleApp, tmp_path: Path,
                                                            monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("CDM_CONSOLE_SESSIONS", str(tmp_path))
    tab = app.sessions
    tab.name.value = "marked"
    tab.record.value = True  # click: record
    app.runtime.resume()  # at 1×: the recorded frames (the replay charts' samples) come at the drawing rate
    wait_until(lambda: app.runtime.status().t >= 0.3)
    app.runtime.set_param("kp", 80.0)
    wait_until(lambda: app.runtime.status().t >= 0.8)
    wait_until(lambda: "Recording" in tab.record_status.content)
    tab.record.value = True  # click again: stop
    app.runtime.pause()
    assert tab.writer is None
    tab.choice.value = "marked"
    tab.actions.value = "Load"
    replay = tab.replay
    assert replay is not None and tab.charts is not None
    tab.timeline.value = replay.t_end  # scrub to the end: the whole session is drawn

    def marked() -> bool:
        handle = tab.charts.handles[0][1] if tab.charts and tab.charts.handles else None
        return handle is not None and handle.data[-1].max() == 1.0 and "Marked: " in tab.replay_status.content \
            and "→ 80 at" in tab.replay_status.content

    wait_until(marked)
