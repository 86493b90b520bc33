"""Always-visible strip above the tabs: the run clock, the gauges (joint torque against ±τ_m), the
tension legend and the notice line where refusals and errors are reported."""

from __future__ import annotations

import html
import math

import viser

from cdm_console.console.colormap import legend_html
from cdm_console.console.runtime import RunStatus
from cdm_console.console.slider_value import show_values_on_thumbs
from cdm_console.sim.simulation import GaugeView, Snapshot


def clock_text(status: RunStatus) -> str:
    """'t = 3.210 s / 18 s · running at 1.00×' (or paused / finished / stopped).

    Milliseconds, so a Step (one control tick, 1 ms on the LIMS elbow) always moves the clock;
    the achieved speed is never shown below zero.
    """
    if status.fault:
        state = "**stopped**"
    elif status.finished:
        state = "**finished**"
    elif status.paused:
        state = "**paused**"
    else:
        state = f"running at {max(0.0, status.achieved_speed):.2f}×"
    return f"t = {status.t:.3f} s / {status.duration_s:g} s · {state}"


def reading(x: float) -> str:
    """A gauge number with its sign: two decimals, or two significant digits when that would read 0.00."""
    return f"{x:+.2f}" if x == 0.0 or abs(x) >= 0.005 else f"{x:+.2g}"


def gauge_html(gauge: GaugeView) -> str:
    """A horizontal bar spanning 1.25 × the bounds, the bounds marked, the value as a needle."""
    span = 1.25 * max(abs(gauge.low), abs(gauge.high), 1e-9)

    def at(x: float) -> float:
        return 100.0 * (min(max(x, -span), span) + span) / (2.0 * span)

    bounds = f"[{reading(gauge.low)}, {reading(gauge.high)}]"
    if not math.isfinite(gauge.value):  # no reading yet (a paused run at t = 0): neither inside nor out
        return (f'<div class="cdm-gauge" style="font-size:0.75em;padding:0 0.5em 0.4em 0.5em">'
                f"<b>{html.escape(gauge.label)}</b> {html.escape(gauge.unit)}: no reading yet {bounds}</div>")
    inside = gauge.low <= gauge.value <= gauge.high
    colour = "#2b8a3e" if inside else "#e03131"
    state = "within bounds" if inside else "OUT OF BOUNDS"
    return (
        '<div class="cdm-gauge" style="font-size:0.75em;padding:0 0.5em 0.4em 0.5em">'
        f"<div><b>{html.escape(gauge.label)}</b> = <span class=\"cdm-gauge-value\">{reading(gauge.value)}</span> "
        f"{html.escape(gauge.unit)} <span style=\"color:{colour}\">{state}</span> {bounds}</div>"
        '<div style="position:relative;height:12px;background:#eee;border-radius:2px">'
        f'<div style="position:absolute;left:{at(gauge.low):.1f}%;width:{at(gauge.high) - at(gauge.low):.1f}%;'
        'height:100%;background:#d3f9d8"></div>'
        f'<div style="position:absolute;left:{at(gauge.low):.1f}%;height:100%;border-left:2px dashed #7f3fbf"></div>'
        f'<div style="position:absolute;left:{at(gauge.high):.1f}%;height:100%;border-left:2px dashed #7f3fbf"></div>'
        f'<div style="position:absolute;left:{at(0.0):.1f}%;height:100%;border-left:1px solid #999"></div>'
        f'<div style="position:absolute;left:calc({at(gauge.value):.1f}% - 2px);width:4px;height:100%;'
        f'background:{colour}"></div></div></div>'
    )


class HeaderPanel:
    """Clock, gauges, legend and notice, placed in the GUI container active at creation."""

    def __init__(self, gui: viser.GuiApi) -> None:
        self.clock = gui.add_markdown("")
        self._gauges = gui.add_html("")
        self._legend = gui.add_html("")
        self._notice = gui.add_markdown("")
        self._slider_style = show_values_on_thumbs(gui)
        self._legend_limits: tuple[float, float] | None = None
        self._gauge_text = ""

    def draw(self, snapshot: Snapshot) -> None:
        """Refresh the gauges, and the legend when the limits change."""
        text = "".join(gauge_html(g) for g in snapshot.gauges)
        if text != self._gauge_text:
            self._gauges.content = text
            self._gauge_text = text
        if snapshot.cables:
            limits = (snapshot.cables[0].low_limit_n, snapshot.cables[0].high_limit_n)
            if limits != self._legend_limits:
                self._legend.content = legend_html(*limits)
                self._legend_limits = limits

    def show_clock(self, status: RunStatus) -> None:
        """Refresh the run clock."""
        self.clock.content = clock_text(status)

    @property
    def notice(self) -> str:
        """The notice line's current text."""
        return self._notice.content

    def show_notice(self, text: str) -> None:
        """Replace the notice line (empty clears it)."""
        self._notice.content = text
