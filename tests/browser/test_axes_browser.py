"""The live charts' y axes read well in the browser: named scale or offset, a range for a flat signal,
room for the top tick label, tick labels that differ.

uPlot writes at most three decimals per tick, so the console shows small signals scaled and
signals that vary little around a large value with an offset taken out, both named in the chart's
title (see `console/axis_view.py`). Checked on real charts in Chromium through viser's uPlot
testpoint (uPlot draws its tick labels on the canvas; it keeps the strings it drew): a small
signal (the LIMS elbow's θ̃, 10⁻³ deg), an offset signal (CDSM's |π̃| near π/4) and a flat one
(the Zylon arm's joint error during its hold).
"""

from __future__ import annotations

from collections.abc import Callable

import pytest
from playwright.sync_api import Page

from cdm_console.console.app import ConsoleApp
from cdm_console.console.axis_view import AxisView

from .operator import choose, open_tab
from .test_console import wait_for

pytestmark = [pytest.mark.browser, pytest.mark.timeout(240)]

AXES = """() => Object.entries((window.__viserTestpoints || {}).uplots || {}).map(([uuid, {chart}]) => {
  const axis = chart.axes[1], splits = axis._splits || [], labels = axis._values || [];
  const top = splits.length ? Math.max(...splits) : null;
  const fontPx = Array.isArray(axis.font) ? axis.font[1] / devicePixelRatio : 12;
  const labelTop = top === null ? null : chart.bbox.top / devicePixelRatio + chart.valToPos(top, "y") - fontPx / 2;
  return [uuid, chart.root.querySelector(".u-title")?.textContent ?? "", labels.map(String),
          chart.scales.y.min, chart.scales.y.max, labelTop];
})"""
"""Each chart the page draws: (uuid, title, y tick labels as drawn, y range, top of the top tick's label in
CSS px from the canvas top)."""


def read_well(page: Page, app: ConsoleApp, wanted: Callable[[AxisView], bool]) -> bool:
    """Every chart of the run reads well in the page, and one of them is shown with a view that is `wanted`."""
    plots = app.charts.plots
    if plots is None:
        return False
    expected = {handle._impl.uuid: (view, view.title(spec.title, spec.unit))
                for handle, view, spec in zip(plots.handles, plots.views, plots.specs, strict=False)}
    drawn = {uuid: rest for uuid, *rest in page.evaluate(AXES) if uuid in expected}
    if set(drawn) != set(expected):
        return False  # a chart is still being replaced
    for uuid, (title, labels, low, high, label_top) in drawn.items():
        view, expected_title = expected[uuid]
        if title != expected_title or len(labels) < 2 or len(set(labels)) < len(labels) or label_top < 0:
            return False
        if view.flat is not None and (low, high) != pytest.approx(view.flat):
            return False
    return any(wanted(view) for view, _ in expected.values())


def switch_to(page: Page, app: ConsoleApp, robot: str) -> None:
    """Pick a robot on the Run tab and wait for its run to go."""
    choose(page, "Robot", robot)
    wait_for(lambda: app.runtime.spec is not None and app.runtime.spec.robot == robot
             and app.runtime.status().t > 0.5, timeout_s=90)


def test_small_offset_and_flat_signals_read_well(console: ConsoleApp, page: Page) -> None:
    open_tab(page, "Run")
    # The LIMS elbow tracks to 10⁻³ deg: θ̃ is shown scaled, and says so.
    wait_for(lambda: read_well(page, console, lambda view: view.exponent < 0 and not view.offset), timeout_s=60)
    assert any(title.startswith("θ̃ [10⁻") for _, title, *_ in page.evaluate(AXES))
    # CDSM's |π̃| stays within 10⁻⁴ of π/4: shown with the offset taken out.
    switch_to(page, console, "cdsm_3dof")
    wait_for(lambda: read_well(page, console, lambda view: view.offset != 0.0), timeout_s=60)
    # The Zylon arm holds still at first: its joint error is flat at 0 and gets a fixed range, not 0-100.
    switch_to(page, console, "zylon_6dof")
    wait_for(lambda: read_well(page, console, lambda view: view.flat is not None), timeout_s=60)
    switch_to(page, console, "lims_elbow")  # leave the shared console as the other tests expect it
