"""The header's gauge: a value with no reading yet (NaN before the first tick) is neither within nor out of bounds."""

from __future__ import annotations

from cdm_console.console.panels.header import gauge_html
from cdm_console.sim.simulation import GaugeView


def _gauge(value: float) -> GaugeView:
    return GaugeView(label="τ̂", unit="N·m", value=value, low=-5.0, high=5.0)


def test_a_gauge_without_a_reading_says_so() -> None:
    text = gauge_html(_gauge(float("nan")))
    assert "no reading yet" in text and "OUT OF BOUNDS" not in text and "nan" not in text


def test_a_gauge_reads_inside_and_outside_its_bounds() -> None:
    assert "within bounds" in gauge_html(_gauge(4.9))
    assert "OUT OF BOUNDS" in gauge_html(_gauge(-5.1))


def test_a_tiny_bound_is_not_written_as_zero() -> None:
    text = gauge_html(GaugeView(label="(46)", unit="m/s", value=0.0, low=0.0, high=2e-8))
    assert "[+0.00, +2e-08]" in text and "= <span class=\"cdm-gauge-value\">+0.00</span>" in text
    assert "[-5.00, +5.00]" in gauge_html(_gauge(1.0))  # ordinary bounds keep two decimals
