"""The fixed tension colour map and its legend: the same colour always means the same tension band.

Below the low limit (F_0) a cable is drawn in warning colours, from red (slack) to orange; from
F_0 to the high end of the map it runs through a calm green-to-blue ramp. Slack cables are grey.
"""

from __future__ import annotations

SLACK_RGB = (150, 150, 150)
"""A cable carrying no tension at all."""
LOW_RGB = ((220, 30, 30), (245, 150, 30))
"""Ramp from just-above-slack to just-below the low limit."""
OK_RGB = ((40, 170, 90), (40, 110, 210), (110, 40, 180))
"""Ramp from the low limit to the high end of the map (clipped above)."""


def _ramp(stops: tuple[tuple[int, int, int], ...], x: float) -> tuple[int, int, int]:
    x = min(max(x, 0.0), 1.0) * (len(stops) - 1)
    i = min(int(x), len(stops) - 2)
    a, b, f = stops[i], stops[i + 1], x - i
    return round(a[0] + (b[0] - a[0]) * f), round(a[1] + (b[1] - a[1]) * f), round(a[2] + (b[2] - a[2]) * f)


def tension_rgb(tension_n: float, low_limit_n: float, high_limit_n: float) -> tuple[int, int, int]:
    """Colour of a cable at `tension_n` for its limits."""
    if tension_n <= 1e-9:
        return SLACK_RGB
    if tension_n < low_limit_n:
        return _ramp(LOW_RGB, tension_n / low_limit_n)
    span = max(high_limit_n - low_limit_n, 1e-9)
    return _ramp(OK_RGB, (tension_n - low_limit_n) / span)


def tension_state(tension_n: float, low_limit_n: float) -> str:
    """'slack', 'low' (below the limit) or 'ok'."""
    if tension_n <= 1e-9:
        return "slack"
    return "low" if tension_n < low_limit_n else "ok"


def _css(rgb: tuple[int, int, int]) -> str:
    return f"rgb({rgb[0]},{rgb[1]},{rgb[2]})"


def legend_html(low_limit_n: float, high_limit_n: float) -> str:
    """An HTML colour bar 0 → F_0 → max with the slack swatch, for the scene's legend panel."""
    low_frac = 100.0 * low_limit_n / max(high_limit_n, 1e-9)
    # centred on its mark, unless the mark is so near 0 that the label would cover the "0"
    shift = "-50%" if low_frac >= 15.0 else "0"
    stops = [f"{_css(LOW_RGB[0])} 0%", f"{_css(LOW_RGB[1])} {low_frac:.1f}%"]
    for k, rgb in enumerate(OK_RGB):
        stops.append(f"{_css(rgb)} {low_frac + (100.0 - low_frac) * k / (len(OK_RGB) - 1):.1f}%")
    return (
        '<div class="cdm-legend" style="font-size:0.75em;padding:0 0.5em">'
        "<div><b>Cable tension</b></div>"
        f'<div style="height:10px;border-radius:2px;background:linear-gradient(to right,{",".join(stops)})"></div>'
        '<div style="position:relative;height:1.2em">'
        '<span style="position:absolute;left:0">0</span>'
        f'<span style="position:absolute;left:{low_frac:.1f}%;transform:translateX({shift})">'
        f"F₀ {low_limit_n:g} N</span>"
        f'<span style="position:absolute;right:0">{high_limit_n:g} N</span></div>'
        f'<div><span style="display:inline-block;width:10px;height:10px;background:{_css(SLACK_RGB)}"></span> slack'
        f' &nbsp; <span style="display:inline-block;width:10px;height:10px;background:{_css(LOW_RGB[0])}"></span>'
        " below F₀ (flagged)</div></div>"
    )
