"""Typed garbage is refused quoting it, in whichever box of the page it is typed: Tune, Calibrate, Studies.

viser's number box beside each slider parses typed text in the browser ("5,5" becomes 55) and
is hidden: the operator reads each slider's value on its thumb and types exact values in "Type
a value". Every number box an operator can see or reach with the keyboard is typed into.
"""

from __future__ import annotations

import pytest
from playwright.sync_api import Page, expect

from cdm_console.console.app import ConsoleApp
from cdm_console.console.param_widgets import param_label, to_widget

from .operator import open_tab, slider, text_box
from .test_console import sees, wait_for

pytestmark = [pytest.mark.browser, pytest.mark.timeout(180)]

GARBAGE = ("1e308", "5,5", "abc", "NaN", "")

NUMBER_BOXES = """() => Array.from(document.querySelectorAll("input.mantine-NumberInput-input")).filter(e => !e.readOnly
  && !e.disabled && e.getClientRects().length > 0 && getComputedStyle(e).visibility !== "hidden").map(e => e.id)"""
"""The ids of the number boxes the page shows that accept typing."""

BOXES = ".mantine-Slider-root + .mantine-NumberInput-root input"
"""viser's number box beside a slider."""


THUMBS = """() => Object.fromEntries(Array.from(document.querySelectorAll(".mantine-Slider-root")).map(root => [
  document.querySelector(`label[for="${root.id}"]`)?.textContent,
  getComputedStyle(root.querySelector("[role=slider]"), "::after").content.replace(/^"|"$/g, "")]))"""
"""Each slider's label and the value written on its thumb."""


def shows(page: Page, held: dict[str, float]) -> bool:
    """Whether every slider labelled in `held` shows the value held for it on its thumb."""
    shown = page.evaluate(THUMBS)
    return all(label in shown and shown[label] not in ("", "none") and float(shown[label]) == pytest.approx(value)
               for label, value in held.items())


def test_garbage_is_refused_in_every_box_and_sliders_show_their_values(console: ConsoleApp, page: Page) -> None:
    open_tab(page, "Tune")
    widgets = console.tune.widgets
    assert widgets is not None
    held = {param_label(p): to_widget(p, widgets.values[name])
            for name, p in widgets.params.items() if p.kind in ("int", "float")}
    wait_for(lambda: shows(page, held))  # each slider shows the value it holds on its thumb
    boxes = page.locator(BOXES)
    assert boxes.count() >= len(held)  # viser made them (Tune and the plot window) ...
    for k in range(boxes.count()):
        expect(boxes.nth(k)).to_be_hidden()  # ... and the operator sees none of them
    thumb = slider(page, "τ_m — joint-torque bound [N·m]")
    thumb.focus()
    thumb.press("Tab")  # the keyboard goes on to the next control, not into a hidden box
    assert page.evaluate("() => document.activeElement.closest('.mantine-NumberInput-root') === null")

    visible_boxes = page.evaluate(NUMBER_BOXES)
    assert visible_boxes == [], f"number boxes that parse in the browser are shown: {visible_boxes}"
    typed = text_box(page, "Typed value")
    label = console.tune.typed.choice.value
    before = dict(widgets.values)
    for garbage in GARBAGE:
        for box in [typed, *(page.locator(f'[id="{uid}"]') for uid in visible_boxes)]:
            box.fill(garbage)
            box.press("Enter")
        sees(page, f'Refused "{garbage}" typed for {label}')
        assert widgets.values == before and console.runtime.sim.params.as_dict() == before
    assert shows(page, held)


def test_garbage_in_the_known_load_and_the_study_counts_is_refused_and_changes_nothing(console: ConsoleApp,
                                                                                       page: Page) -> None:
    calibrate, studies = console.calibrate, console.studies
    calibrate.real_time.value = False  # the first slow motion test as fast as the simulation goes
    open_tab(page, "Calibrate")
    page.get_by_role("button", name="Start").click()
    for title in ("Slow motion test 1", "Hang the known load"):
        next_button = page.get_by_role("button", name="Next")
        expect(next_button).to_be_enabled(timeout=60_000)
        next_button.click()
        sees(page, title, timeout_s=60)
    p = calibrate.procedure
    assert p is not None and p.current.key == "attach_load"
    kept = p.params["known_load_kg"]
    load = text_box(page, "Known load (kg)")
    expect(load).to_be_enabled()
    for garbage in GARBAGE:
        load.fill(garbage)
        load.press("Enter")
        sees(page, f'Refused "{garbage}" typed for Known load (kg)')
        expect(load).to_have_value(f"{kept:g}")  # the box shows the mass still in use again
        load.fill(garbage)
        console.report("")
        page.get_by_role("button", name="Next").click()  # Next applies the typed load first: refused, it stays
        wait_for(lambda g=garbage: f'Refused "{g}" typed for Known load (kg)' in console.header.notice)
        expect(load).to_have_value(f"{kept:g}")
        assert p.current.key == "attach_load" and p.params["known_load_kg"] == kept
    open_tab(page, "Studies")
    for label, launch, in_use in (("Monte-Carlo draws", "Monte-Carlo", "20"), ("Tuning budget (runs)", "Tune", "40")):
        box = text_box(page, label)
        for garbage in GARBAGE:
            box.fill(garbage)
            page.get_by_role("button", name=launch).click()
            sees(page, f'Refused "{garbage}" typed for {label}')
            expect(box).to_have_value(in_use)
            assert not studies.running and studies.spec is None  # nothing launched
