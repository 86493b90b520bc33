"""A fixed-capacity ring buffer of named scalar signals: what the live plots draw from.

The sim thread appends one sample every few milliseconds of sim time; the render loop asks for
the last `span_s` seconds, thinned to at most `max_points` so each plot update stays small.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np


class SignalHistory:
    """Time-stamped samples of a fixed list of signals; the oldest are overwritten when full."""

    def __init__(self, names: Iterable[str], capacity: int = 4096) -> None:
        self.names: tuple[str, ...] = tuple(dict.fromkeys(names))
        self._index = {name: i for i, name in enumerate(self.names)}
        # Each sample is stored twice, in its slot and one capacity further on: the newest samples then always
        # lie in one run of rows, so a window is a slice of the buffer, never a gather across its wrap.
        self._t = np.zeros(2 * capacity)
        self._values = np.full((2 * capacity, len(self.names)), np.nan)
        self._capacity = capacity
        self._count = 0
        self._head = 0

    def __len__(self) -> int:
        return self._count

    def clear(self) -> None:
        """Forget every sample (after a reset the time axis starts again)."""
        self._count = 0
        self._head = 0

    def append(self, t: float, signals: Mapping[str, float]) -> None:
        """Store one sample; signals not named at construction are ignored, missing ones are NaN."""
        row = self._values[self._head]
        row.fill(np.nan)
        for name, value in signals.items():
            i = self._index.get(name)
            if i is not None:
                row[i] = value
        self._values[self._head + self._capacity] = row
        self._t[self._head] = self._t[self._head + self._capacity] = t
        self._head = (self._head + 1) % self._capacity
        self._count = min(self._count + 1, self._capacity)

    def latest_t(self) -> float | None:
        """Time of the newest sample, or None when empty."""
        return None if self._count == 0 else float(self._t[self._head - 1])

    def window(self, names: Iterable[str], span_s: float, max_points: int) -> tuple[np.ndarray, ...]:
        """(t, values of each name…) for the last `span_s` seconds, thinned to ≤ `max_points` rows.

        Names the history does not hold come back as NaN columns.
        """
        return self.windows([names], span_s, max_points)[0]

    def windows(self, groups: Iterable[Iterable[str]], span_s: float, max_points: int) -> list[tuple[np.ndarray, ...]]:
        """`window` for each group of names (one per chart), finding the window's rows once for all of them."""
        groups = [list(names) for names in groups]
        hi = self._head + self._capacity
        lo = hi - self._count
        t = self._t[lo:hi]
        keep = t >= t[-1] - span_s if t.size else np.ones(0, dtype=bool)
        first = lo + int(np.argmax(keep)) if keep.size else hi
        if keep[first - lo:].all():  # the window is the newest rows (time runs forward): a slice
            if np.isfinite(self._values[first:hi]).all():  # and every chart keeps every row: one gather for all
                return self._shared(_thinned_slice(first, hi, max_points), groups)
            rows = np.arange(first, hi)
        else:
            rows = np.arange(lo, hi)[keep]
        finite = np.isfinite(self._values[rows])
        if finite.all():
            return self._shared(_thin(rows, max_points), groups)
        return [self._thinned(rows, finite, names, max_points) for names in groups]

    def _shared(self, order: slice | np.ndarray, groups: list[list[str]]) -> list[tuple[np.ndarray, ...]]:
        """Each group's columns from the same thinned `order` of rows (one gather; the t column is shared).
        Always copies: the charts keep what they are sent, and the buffer moves on."""
        t = self._t[order].copy()
        block = self._values[order].T.copy()  # one contiguous row per signal
        missing = np.full(t.size, np.nan)
        return [(t, *(block[self._index[name]] if name in self._index else missing.copy() for name in names))
                for names in groups]

    def _thinned(self, rows: np.ndarray, finite: np.ndarray, names: list[str],
                 max_points: int) -> tuple[np.ndarray, ...]:
        """The window's columns for `names`, from its `rows` (and which of their values are `finite`)."""
        known = [self._index[name] for name in names if name in self._index]
        # uPlot cannot scale an axis through NaN: rows where a shown signal is undefined are left out.
        order = _thin(rows[np.all(finite[:, known], axis=1)] if known else rows, max_points)
        columns = [self._values[order, self._index[name]] if name in self._index else np.full(order.size, np.nan)
                   for name in names]
        return (self._t[order], *columns)


def _thin(order: np.ndarray, max_points: int) -> np.ndarray:
    """Every k-th of these rows, at most `max_points`, counted from the newest so the latest value is always drawn."""
    stride = max(1, -(-order.size // max_points))
    return order[::-1][::stride][::-1]


def _thinned_slice(first: int, hi: int, max_points: int) -> slice:
    """`_thin` of the rows first..hi-1, as a slice."""
    stride = max(1, -(-(hi - first) // max_points))
    return slice(hi - 1 - stride * ((hi - first - 1) // stride), hi, stride) if hi > first else slice(hi, hi)
