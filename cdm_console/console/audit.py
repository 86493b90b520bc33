"""Who changed what: every steering action with the client, its role, its address and the time.

The log keeps the latest events for the Status tab and echoes each as one line on stderr (the
console's log). Parameter changes also carry their actor into the session being recorded.
"""

from __future__ import annotations

import sys
import threading
from collections import deque
from collections.abc import Callable
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from typing import Any

import viser


@dataclass(frozen=True)
class Actor:
    """One connected tab as the audit names it."""

    client: int
    role: str
    address: str

    def as_dict(self) -> dict[str, Any]:
        """The actor as stored in a session's `param_changes` (`by`)."""
        return asdict(self)

    def __str__(self) -> str:
        return f"client {self.client} ({self.role}, {self.address})"


@dataclass(frozen=True)
class AuditEvent:
    """One action: when (UTC), who, what."""

    utc: str
    actor: Actor
    action: str

    def line(self) -> str:
        """The event as one log line."""
        return f"{self.utc} {self.actor}: {self.action}"


def _echo(line: str) -> None:
    print(f"cdm-console: audit: {line}", file=sys.stderr, flush=True)


class AuditLog:
    """The latest `keep` events, oldest first; listeners hear of each new one."""

    def __init__(self, keep: int = 200, echo: Callable[[str], None] | None = _echo) -> None:
        self._events: deque[AuditEvent] = deque(maxlen=keep)
        self._lock = threading.Lock()
        self._echo = echo
        self._listeners: list[Callable[[AuditEvent], None]] = []

    def record(self, actor: Actor, action: str) -> AuditEvent:
        """Log one action now."""
        event = AuditEvent(datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"), actor, action)
        with self._lock:
            self._events.append(event)
            listeners = list(self._listeners)
        if self._echo is not None:
            self._echo(event.line())
        for listener in listeners:
            listener(event)
        return event

    def events(self) -> list[AuditEvent]:
        """Every kept event, oldest first."""
        with self._lock:
            return list(self._events)

    def on_record(self, listener: Callable[[AuditEvent], None]) -> None:
        """Call `listener(event)` after each new event."""
        with self._lock:
            self._listeners.append(listener)


def control_action(handle: Any, value: Any) -> str | None:
    """What a client's message to a discrete control (button, dropdown, checkbox) does, in words.

    Sliders, numbers and text are not described here: their values settle before they commit,
    and the commit is what the audit records (see `ParamWidgets`). None: not a discrete control,
    or a value it already has.
    """
    if isinstance(handle, viser.GuiButtonHandle):
        return f"pressed {handle.label}"
    if isinstance(handle, viser.GuiButtonGroupHandle):
        return f"pressed {handle.label}: {_short(value)}"
    if isinstance(handle, viser.GuiDropdownHandle | viser.GuiCheckboxHandle) and value != handle.value:
        return f"set {handle.label} to {_short(value)}"
    return None


def _short(value: Any, limit: int = 60) -> str:
    """A client-sent value as the log shows it: never longer than `limit` characters."""
    text = str(value)
    return text if len(text) <= limit else text[: limit - 1] + "…"


def audit_markdown(events: list[AuditEvent], shown: int = 12) -> str:
    """The Status tab's "Who changed what" block: the latest events, newest first."""
    if not events:
        return "### Who changed what\nNothing changed yet."
    lines = [f"- {e.utc[11:19]} **{e.actor.role}** client {e.actor.client} ({e.actor.address}): {e.action}"
             for e in reversed(events[-shown:])]
    return "### Who changed what\n" + "\n".join(lines)
