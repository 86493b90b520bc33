"""A client's widget value is kept only when it is what a browser sends: the widget's kind, finite, bounded."""

from __future__ import annotations

import pytest

from cdm_console.console.client_values import MAX_INT, MAX_TEXT, value_fits


@pytest.mark.parametrize(("current", "value"), [
    (1.0, 2.5), (1.0, 3), (3, 4.0), (3, -7), (False, True), ("a", "b" * MAX_TEXT), ((1.0, 2.0), [3, 4.5]),
])
def test_browser_values_fit(current: object, value: object) -> None:
    assert value_fits(current, value)


@pytest.mark.parametrize(("current", "value"), [
    (1.0, 2**64), (1.0, float("nan")), (1.0, float("inf")), (1.0, "5"), (1.0, True), (3, 3.5), (3, MAX_INT * 2),
    (False, 1), ("a", {"x": 1}), ("a", "b" * (MAX_TEXT + 1)), ((1.0, 2.0), [1.0]), ((1.0, 2.0), [1.0, None]),
    (None, None),
])
def test_garbage_does_not_fit(current: object, value: object) -> None:
    assert not value_fits(current, value)
