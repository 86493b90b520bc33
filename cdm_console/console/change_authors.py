"""Who asked for each logged parameter change of a run, so a recorded session names them.

The run's log (`Simulation.param_changes()`) holds (sim time, name, value) in the order the
changes were asked for; every change the console asks for is queued here in the same order with
its author, and matched to the log as the log grows. A change logged without a queued author
(one made by the server itself) has none.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence
from typing import Any


class ChangeAuthors:
    """The authors of one run's logged parameter changes, by index in its log."""

    def __init__(self) -> None:
        self._queued: deque[tuple[str, dict[str, Any] | None]] = deque()
        self._authors: list[dict[str, Any] | None] = []

    def queued(self, name: str, by: dict[str, Any] | None) -> None:
        """A change of `name` was asked for (by `by`) and will be logged when the next tick applies it."""
        self._queued.append((name, by))

    def sync(self, log: Sequence[tuple[float, str, Any]]) -> None:
        """Match the log's new entries to the queued authors, oldest first."""
        while len(self._authors) < len(log):
            name = log[len(self._authors)][1]
            by = None
            if self._queued and self._queued[0][0] == name:
                by = self._queued.popleft()[1]
            self._authors.append(by)

    def restart(self) -> None:
        """The run was reset: its log starts empty and the waiting changes were applied unlogged."""
        self._queued.clear()
        self._authors.clear()

    def author(self, index: int) -> dict[str, Any] | None:
        """Who asked for the change at `index` of the log (None: not known, or the server)."""
        return self._authors[index] if 0 <= index < len(self._authors) else None
