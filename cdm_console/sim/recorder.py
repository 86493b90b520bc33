"""Column store for a run: one row per control tick, appended in place, read back as arrays."""

from __future__ import annotations

import numpy as np


class Recorder:
    """Fixed set of float columns, grown by doubling; `rows(start)` returns views copied out."""

    def __init__(self, columns: tuple[str, ...], capacity: int = 4096) -> None:
        self.columns = columns
        self.index = {name: i for i, name in enumerate(columns)}
        self._data = np.empty((capacity, len(columns)))
        self.length = 0

    @property
    def data(self) -> np.ndarray:
        """The whole buffer (rows beyond `length` unused): what a compiled tick writes rows into."""
        return self._data

    def reserve(self, rows: int) -> None:
        """Make room for `rows` rows in all (doubling), so that a compiled tick can write them in place."""
        while self._data.shape[0] < rows:
            self._data = np.concatenate([self._data, np.empty_like(self._data)])

    def append(self, row: list[float]) -> None:
        """Add one row (values in column order)."""
        if self.length == self._data.shape[0]:
            self._data = np.concatenate([self._data, np.empty_like(self._data)])
        self._data[self.length] = row
        self.length += 1

    def rows(self, start: int = 0) -> dict[str, np.ndarray]:
        """Columns from row `start` on, as independent arrays."""
        block = self._data[start : self.length]
        return {name: block[:, i].copy() for i, name in enumerate(self.columns)}

    def views(self) -> dict[str, np.ndarray]:
        """Every column, all rows, as views (no copy: read them before the next append)."""
        block = self._data[: self.length]
        return {name: block[:, i] for i, name in enumerate(self.columns)}

    def column(self, name: str) -> np.ndarray:
        """One column, all rows (a view: do not keep it across appends)."""
        return self._data[: self.length, self.index[name]]

    def last(self, name: str) -> float:
        """Latest value of a column (nan when empty)."""
        return float(self._data[self.length - 1, self.index[name]]) if self.length else float("nan")
