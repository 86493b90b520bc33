"""The signal history behind the plots: rolling window, thinning, and rows uPlot cannot draw."""

from __future__ import annotations

import math

import numpy as np

from cdm_console.console.history import SignalHistory


def test_window_keeps_the_last_span_and_the_newest_sample() -> None:
    history = SignalHistory(["a"], capacity=100)
    for k in range(250):  # wraps the ring buffer twice
        history.append(0.01 * k, {"a": float(k)})
    t, a = history.window(["a"], 0.5, max_points=1000)
    assert t[-1] == 0.01 * 249 and a[-1] == 249.0
    assert t[0] >= 2.49 - 0.5 - 1e-9 and np.all(np.diff(t) > 0)


def test_window_is_thinned_to_max_points() -> None:
    history = SignalHistory(["a"], capacity=5000)
    for k in range(3000):
        history.append(0.01 * k, {"a": float(k)})
    t, _ = history.window(["a"], 30.0, max_points=500)
    assert len(t) <= 500 and t[-1] == 0.01 * 2999


def test_rows_with_an_undefined_shown_signal_are_left_out() -> None:
    history = SignalHistory(["a", "b"])
    history.append(0.0, {"a": math.nan, "b": 1.0})  # e.g. nothing recorded yet right after a reset
    history.append(0.01, {"a": 1.0, "b": 2.0})
    history.append(0.02, {"b": 3.0})  # 'a' missing
    t, a = history.window(["a"], 10.0, max_points=100)
    assert list(t) == [0.01] and list(a) == [1.0]
    t, b = history.window(["b"], 10.0, max_points=100)
    assert list(b) == [1.0, 2.0, 3.0]


def test_charts_get_the_same_columns_whether_or_not_another_signal_is_undefined() -> None:
    """All rows defined: one gather serves every chart; one undefined value elsewhere: each chart its own rows."""
    clean, holed = SignalHistory(["a", "b", "c"], capacity=700), SignalHistory(["a", "b", "c"], capacity=700)
    for k in range(1000):  # wraps the ring buffer
        row = {"a": math.sin(0.01 * k), "b": float(k), "c": 1.0}
        clean.append(0.01 * k, row)
        holed.append(0.01 * k, {**row, "c": math.nan} if k == 900 else row)
    groups = [["a"], ["b", "a"], ["nowhere"]]
    for shared, own in zip(clean.windows(groups, 5.0, 100), holed.windows(groups, 5.0, 100), strict=True):
        assert len(shared) == len(own) and len(shared[0]) <= 100
        for x, y in zip(shared, own, strict=True):
            assert np.array_equal(x, y, equal_nan=True)


def test_a_window_taken_stays_what_it_was_while_the_buffer_moves_on() -> None:
    history = SignalHistory(["a"], capacity=50)
    for k in range(80):
        history.append(0.01 * k, {"a": float(k)})
    t, a = history.window(["a"], 0.1, max_points=100)
    kept = (t.copy(), a.copy())
    for k in range(80, 200):  # overwrites every slot the window came from
        history.append(0.01 * k, {"a": -1.0})
    assert np.array_equal(t, kept[0]) and np.array_equal(a, kept[1]) and a[-1] == 79.0
