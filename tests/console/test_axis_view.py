"""Chart y values shown so that three-decimal tick labels differ: a power of ten, an offset, a flat range."""

from __future__ import annotations

import numpy as np
import pytest

from cdm_console.console.axis_view import AxisView, view_for


def ticks(shown: np.ndarray, count: int = 5) -> list[str]:
    """Tick labels as uPlot writes them (at most three decimals) at evenly spaced values over the shown range."""
    return [f"{round(v, 3):g}" for v in np.linspace(shown.min(), shown.max(), count)]


@pytest.mark.parametrize("values", [
    np.linspace(0.0, 0.0015, 50),  # read "0.002, 0.001, 0.001, 0" unscaled
    0.785 + np.linspace(-2e-6, 2e-6, 50),  # read "0.785, 0.785"
    np.linspace(-3e-7, 2e-7, 50),
    12_000.0 + np.linspace(0.0, 0.5, 50),
    np.linspace(-15.0, 30.0, 50),
])
def test_ticks_differ_and_stay_short(values: np.ndarray) -> None:
    view = view_for(values, AxisView())
    shown = view.show(values)
    labels = ticks(shown)
    assert len(set(labels)) == len(labels), labels
    assert max(abs(shown)) < 1e4 and view.flat is None
    np.testing.assert_allclose(shown * 10.0 ** view.exponent + view.offset, values, rtol=0, atol=1e-12 * 12_000)


def test_an_ordinary_signal_keeps_its_plain_title() -> None:
    view = view_for(np.linspace(-15.0, 30.0, 50), AxisView())
    assert view == AxisView() and view.title("θ and θ_d", "deg") == "θ and θ_d [deg]"


def test_the_title_names_the_power_of_ten_and_the_offset() -> None:
    assert view_for(np.linspace(0.0, 0.0015, 9), AxisView()).title("θ̃", "deg") == "θ̃ [10⁻³ deg]"
    view = view_for(0.785 + np.linspace(-2e-6, 2e-6, 9), AxisView())
    assert view.title("q", "rad") == f"q − {view.offset:g} [10⁻⁶ rad]" and view.offset == pytest.approx(0.785)


def test_a_view_that_still_fits_is_kept() -> None:
    view = view_for(np.linspace(0.0, 0.0015, 9), AxisView())
    assert view_for(np.linspace(0.0, 0.004, 9), view) == view  # no new title (and chart) for a growing signal


@pytest.mark.parametrize(("level", "expected"), [(0.0, (-1.0, 1.0)), (25.0, (22.5, 27.5)), (-4e-5, (-44.0, -36.0))])
def test_a_flat_signal_gets_a_range_around_its_value(level: float, expected: tuple[float, float]) -> None:
    view = view_for(np.full(30, level), AxisView())
    assert view.flat == pytest.approx(expected)
    assert view_for(np.linspace(0.0, 1.0, 9), view).flat is None  # and auto range again once it moves


def test_a_view_made_for_a_tiny_start_is_left_once_the_signal_grows() -> None:
    start = view_for(15.0 + np.linspace(0.0, 2e-3, 9), AxisView())  # a run's first samples: θ barely moved
    assert (start.exponent, start.offset) == (-3, 15.0)
    grown = view_for(15.0 + np.linspace(0.0, 1.5, 9), start)  # read "θ − 15 [10⁻³ deg]" up to 1,500 before
    assert grown == AxisView() and max(abs(grown.show(np.array([15.0, 16.5])))) < 1e3


def test_a_signal_that_reads_well_as_it_is_is_shown_as_it_is() -> None:
    assert view_for(np.linspace(0.0, 1500.0, 9), AxisView()) == AxisView()  # "1,500 N", not "1.5 [10³ N]"
    assert view_for(np.linspace(0.0, 1500.0, 9), AxisView(3)) == AxisView(3)  # a scaled view that fits stays


def test_a_dimensionless_scale_is_not_followed_by_a_dash() -> None:
    assert AxisView(-18).title("σ_e1", "-") == "σ_e1 [10⁻¹⁸]" and AxisView().title("σ_e1", "-") == "σ_e1 [-]"


def test_nothing_finite_keeps_the_view() -> None:
    view = AxisView(-3)
    assert view_for(np.full(4, np.nan), view) is view
