"""Live parameter changes of a run: refused at once if invalid, applied at the next tick, logged.

Every robot's simulation uses this, so a change behaves the same everywhere: an out-of-range value
is refused when it is asked for (naming its range), a valid one never lands in the middle of a
tick, and the log (sim time, name, value) is what sessions record of the run.
"""

from __future__ import annotations

from typing import Any

from cdm_console.params import ParamSet


class ParamChanges:
    """The changes waiting for the next tick and the log of those applied since the last reset."""

    def __init__(self, params: ParamSet) -> None:
        self.params = params
        self._waiting: list[tuple[str, Any]] = []
        self._log: list[tuple[float, str, Any]] = []

    def request(self, name: str, value: Any) -> Any:
        """Validate `value` now (ParamError naming the range) and queue it; returns the stored value."""
        stored = self.params.checked(name, value, pending=dict(self._waiting))
        self._waiting.append((name, stored))
        return stored

    def apply(self, t: float) -> list[tuple[str, Any]]:
        """Store the waiting changes in the parameter set and log them at sim time `t`; returns them."""
        applied = self._take()
        self._log.extend((t, name, value) for name, value in applied)
        return applied

    def restart(self) -> list[tuple[str, Any]]:
        """At a reset: store the waiting changes unlogged (the new run starts with them), clear the log."""
        applied = self._take()
        self._log.clear()
        return applied

    def waiting(self) -> list[tuple[str, Any]]:
        """Validated changes not applied yet, oldest first."""
        return list(self._waiting)

    def log(self) -> list[tuple[float, str, Any]]:
        """Applied changes as (sim time, name, value), oldest first."""
        return list(self._log)

    def _take(self) -> list[tuple[str, Any]]:
        taken, self._waiting = self._waiting, []
        for name, value in taken:
            self.params.values[name] = value
        return taken
