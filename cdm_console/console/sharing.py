"""Sharing one console safely: the access rules applied to its server, what each role may send, and the audit.

`Sharing.start_server` opens the viser server with every request decided by `AccessControl`,
drops any message that would change shared state unless it comes from a tab that steers, and
records every steering action of those tabs in the `AuditLog`.
"""

from __future__ import annotations

import threading
import time
from collections import Counter
from collections.abc import Callable
from typing import Any

import viser

from cdm_console.console import viser_hooks
from cdm_console.console.access import OPERATOR, AccessControl
from cdm_console.console.audit import Actor, AuditLog, control_action
from cdm_console.console.client_values import value_fits

READ_ONLY_MESSAGES = frozenset(
    {"ViewerCameraMessage", "GetRenderResponseMessage", "LocalStorageGetItemResponseMessage"})
"""What a tab that does not steer may still send: its own camera and answers to the server's requests."""
NEVER_ACCEPTED = frozenset({"ShareUrlRequest", "ShareUrlDisconnect"})
"""Refused from every tab: opening a public share tunnel is not something the console offers."""
REFUSAL_AUDIT_PERIOD_S = 1.0
"""At most one refused attempt per tab and period goes to the audit (a flooding client must not drown it)."""
REVOKED_CODE = 4403
"""Websocket close code for a tab whose token was rotated away."""


class Sharing:
    """Access control and audit of one console's server."""

    def __init__(self, access: AccessControl, audit: AuditLog | None = None) -> None:
        self.access = access
        self.audit = audit or AuditLog()
        self.server: viser.ViserServer | None = None
        self.refused: Counter[int] = Counter()
        """How many messages each client sent that were dropped (it does not steer, or asked for a share link)."""
        self._refused_lock = threading.Lock()
        self._refusal_audited: dict[int, float] = {}
        self._details: dict[str, Callable[[Any], str]] = {}

    def start_server(self, make: Callable[[], viser.ViserServer]) -> viser.ViserServer:
        """Open the server (with `make`) behind the access rules, with the message policy installed."""
        server = viser_hooks.start_server(make, self.access.decide)
        self.server = server
        self.access.port = server.get_port()
        viser_hooks.filter_messages(server, self.allow)
        return server

    # ----------------------------------------------------------------- who is who

    def connection(self, client_id: int) -> Any:
        """The websocket connection of a client (None once gone)."""
        assert self.server is not None
        return viser_hooks.connection_of(self.server, client_id)

    def role(self, client_id: int) -> str | None:
        """The client's current role (None: unknown or revoked)."""
        return self.access.role(client_id, self.connection(client_id))

    def actor(self, client_id: int) -> Actor:
        """The client as the audit names it."""
        grant = self.access.grant(self.connection(client_id))
        return Actor(client_id, self.role(client_id) or "unknown", grant.address if grant else "unknown")

    def actor_of(self, client: viser.ClientHandle | None) -> Actor | None:
        """The actor of a GUI event's client (None for a change made by the server itself)."""
        return None if client is None else self.actor(client.client_id)

    def record(self, client: viser.ClientHandle | None, action: str) -> Actor | None:
        """Audit one action of a client (nothing for the server's own changes); returns its actor."""
        actor = self.actor_of(client)
        if actor is not None:
            self.audit.record(actor, action)
        return actor

    def detail(self, handle: Any, describe: Callable[[Any], str]) -> None:
        """Say more in the audit about what a control does (e.g. which session a Delete removes)."""
        self._details[viser_hooks.handle_uuid(handle)] = describe

    # ----------------------------------------------------------------- the message policy

    def allow(self, client_id: int, message: Any) -> bool:
        """Whether a client's message may reach the shared GUI and scene; audits what a steering tab does."""
        kind = type(message).__name__
        steers = self.role(client_id) == OPERATOR
        if kind in NEVER_ACCEPTED or not (steers or kind in READ_ONLY_MESSAGES) or not self._well_formed(message):
            self._refuse(client_id, message)
            return False
        if steers:
            action = self._action(message)
            if action is not None:
                self.audit.record(self.actor(client_id), action)
        return True

    def _well_formed(self, message: Any) -> bool:
        """A GUI update is what a browser sends: only a value, of the widget's own kind (client_values)."""
        if type(message).__name__ != "GuiUpdateMessage":
            return True
        assert self.server is not None
        if set(message.updates) != {"value"}:
            return False
        handle = viser_hooks.gui_handle(self.server, message.uuid)
        return handle is None or value_fits(handle.value, message.updates["value"])

    def _refuse(self, client_id: int, message: Any) -> None:
        """Count a dropped message; audit the attempt (rate-limited per tab) when it was a control."""
        now = time.monotonic()
        with self._refused_lock:
            self.refused[client_id] += 1
            due = now - self._refusal_audited.get(client_id, -float("inf")) >= REFUSAL_AUDIT_PERIOD_S
        action = self._action(message) if due else None
        if action is not None:
            with self._refused_lock:
                self._refusal_audited[client_id] = now
            self.audit.record(self.actor(client_id), f"refused (does not steer): {action}")

    def _action(self, message: Any) -> str | None:
        """What a message does to the run, in words (None: nothing the audit records)."""
        assert self.server is not None
        kind = type(message).__name__
        action = None
        if kind == "GuiUpdateMessage" and "value" in message.updates:
            handle = viser_hooks.gui_handle(self.server, message.uuid)
            value = message.updates["value"]
            action = None if handle is None else control_action(handle, value)
            describe = self._details.get(message.uuid)
            if action is not None and describe is not None:
                action = f"{action} ({describe(value)})"
        elif kind == "SceneNodeDragMessage" and message.phase in ("start", "end"):
            action = f"{'started' if message.phase == 'start' else 'stopped'} dragging {message.name}"
        elif kind in NEVER_ACCEPTED:
            action = "asked for a public share link"
        return action

    # ----------------------------------------------------------------- tokens

    def rotate(self, keep_client: int | None) -> None:
        """New tokens; every tab let in with the old ones is disconnected, except `keep_client` (who rotated)."""
        assert self.server is not None
        self.access.rotate()
        if keep_client is not None:
            self.access.renew(self.connection(keep_client))
        for client_id in list(self.server.get_clients()):
            if self.access.revoked(self.connection(client_id)):
                viser_hooks.close_connection(self.server, client_id, REVOKED_CODE, "access tokens rotated")
