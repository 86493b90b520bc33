"""The value of every slider shown on its thumb, and viser's number box beside it hidden.

viser puts a number box beside each slider that parses the typed text in the browser: "5,5"
arrives as 55, "1e308" as 1308, and "abc" not at all, so the server cannot refuse what was
typed. The box is hidden by a style sheet (a GUI HTML element: its `<style>` applies to the
page, scripts never run) and the thumb carries the value instead, read from the slider's own
`aria-valuenow`; exact values are typed in the Tune tab's "Type a value", which refuses garbage
quoting it. Keyboard focus moves from a thumb to the next control, never into a hidden box.
"""

from __future__ import annotations

import viser

STYLE = """<style>
.mantine-Slider-root + .mantine-NumberInput-root { display: none; }
.mantine-Slider-root:has(+ .mantine-NumberInput-root) { padding-top: 1.1em !important; }
.mantine-Slider-root:has(+ .mantine-NumberInput-root) .mantine-Slider-thumb::after {
  content: attr(aria-valuenow); position: absolute; bottom: 100%; left: 50%; transform: translateX(-50%);
  margin-bottom: 2px; font-size: 0.65rem; line-height: 1; white-space: nowrap; pointer-events: none;
  color: var(--mantine-color-text);
}
.mantine-Slider-thumb:has(.mantine-Slider-label)::after { visibility: hidden; }
</style>"""
"""Hides each slider's number box and writes the slider's value above its thumb (Mantine's own label,
while it shows during a drag, replaces it)."""


def show_values_on_thumbs(gui: viser.GuiApi) -> viser.GuiHtmlHandle:
    """Add the style sheet to the page (once, in a container that is always shown)."""
    return gui.add_html(STYLE)
