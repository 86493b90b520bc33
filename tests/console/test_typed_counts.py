"""The known load and the study counts are typed as text and parsed by the server: garbage is refused quoting it."""

from __future__ import annotations

import re
from types import SimpleNamespace

import pytest

from cdm_console.calibration.fkin_procedure import FkinCalibration
from cdm_console.calibration.rig import Rig
from cdm_console.console.app import ConsoleApp
from cdm_console.console.calibrate_tab import LOAD
from cdm_console.console.typed_value import typed_number
from cdm_console.params import ParamError

from .conftest import wait_until

GARBAGE = ("1e308", "5,5", "abc", "NaN", "", "2.5", "0")
"""Text no box may take: browser-mangled numbers, words, nothing, a fraction and a zero count (below range)."""


@pytest.mark.parametrize(("label", "kind", "default"), [("Monte-Carlo draws", "mc", 20),
                                                         ("Tuning budget (runs)", "tune", 40)])
def test_a_study_count_is_parsed_here_and_garbage_keeps_the_count_in_use(app: ConsoleApp, label: str, kind: str,
                                                                          default: int) -> None:
    tab = app.studies
    box = tab.draws if kind == "mc" else tab.budget
    tab.param1.value, tab.range1.value = "tau_m", "1:5"  # what a tuning needs besides its budget
    assert box.value == str(default)
    for garbage in GARBAGE:
        box.value = garbage
        refused = f'^Refused "{re.escape(garbage)}" typed for {re.escape(label)}: .*Kept {default}\\.$'
        with pytest.raises(ParamError, match=refused):
            tab.spec_from_form(kind)
        assert box.value == str(default)  # the box shows the count still in use
    box.value = " 7 "
    spec = tab.spec_from_form(kind)
    assert (spec.draws if kind == "mc" else spec.tuning.budget) == 7
    box.value = "abc"
    with pytest.raises(ParamError, match="Kept 7"):
        tab.spec_from_form(kind)
    assert box.value == "7"


def test_garbage_at_launch_is_refused_on_the_notice_line_and_nothing_starts(app: ConsoleApp) -> None:
    app.studies.draws.value = "5,5"
    app.studies.launch.value = "Monte-Carlo"  # as the page's click sends it
    wait_until(lambda: 'Refused "5,5" typed for Monte-Carlo draws' in app.header.notice)
    assert "Kept 20." in app.header.notice and not app.studies.running and app.studies.spec is None


def test_the_known_load_is_parsed_here_and_garbage_keeps_the_mass_in_use(app: ConsoleApp) -> None:
    tab = app.calibrate
    p = FkinCalibration(Rig())
    p.advance()
    while not p.current.ready(p):
        p.work(500)
    p.advance()
    assert p.current.key == "attach_load"
    with tab._lock:
        tab.procedure = p
        tab.load_input.value = f"{p.params['known_load_kg']:g}"
        tab.refresh()
    kept = p.params["known_load_kg"]
    assert not tab.load_input.disabled
    for garbage in ("1e308", "5,5", "abc", "NaN", "", "50"):
        tab.load_input.value = garbage
        tab.next_button.value = "Next"  # a click: the typed load is applied before the wizard moves on
        wait_until(lambda g=garbage: f'Refused "{g}" typed for Known load (kg)' in app.header.notice)
        assert f"Kept {kept!r}." in app.header.notice
        assert p.current.key == "attach_load" and p.params["known_load_kg"] == kept  # nothing moved
        assert tab.load_input.value == f"{kept:g}" and f"Known load used:* {kept:g} kg" in tab.step_md.content
    tab.load_input.value = "1.25"
    tab.load_form.submit()  # Enter in the box
    wait_until(lambda: p.params["known_load_kg"] == 1.25)
    wait_until(lambda: "Known load used:* 1.25 kg" in tab.step_md.content)
    tab.next_button.value = "Next"
    wait_until(lambda: p.current.key == "sweep_loaded")
    assert p.params["known_load_kg"] == 1.25


def test_the_box_shows_the_value_kept_to_its_last_digit() -> None:
    """After garbage the box shows the value in use, which Next or Enter then applies again: it must read back
    as that value, not as a six-digit rounding of it (1.23456789 kg once became 1.23457 kg at the next Next)."""
    box = SimpleNamespace(label="Known load (kg)", value="abc")
    with pytest.raises(ParamError, match=r'^Refused "abc" typed for Known load \(kg\): .*Kept 1\.23456789\.$'):
        typed_number(box, LOAD, 1.23456789)  # type: ignore[arg-type]
    assert LOAD.parse(box.value) == 1.23456789
