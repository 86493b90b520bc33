"""What each tab shows of the sharing rules: its role, read-only controls when it does not steer, the
"take control" hand-over (single-operator mode), the operator's links, and who changed what (Status tab).

Everything here is client-scoped (one set of widgets per tab) except the audit block, which every
tab sees. A tab that does not steer gets a style that disables every shared control in its
browser; the server refuses its messages anyway (`Sharing.allow`).
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import viser

from cdm_console.console import viser_hooks
from cdm_console.console.access import OBSERVER, OPERATOR, WAITING
from cdm_console.console.audit import audit_markdown
from cdm_console.console.sharing import Sharing

ROLE_TEXT = {
    OPERATOR: "**Operator** — this tab steers the run.",
    OBSERVER: "**Observer** — view only: the controls are disabled.",
    WAITING: "**Watching** — another operator tab steers; ask it for control.",
}


def read_only_style(keep_uuid: str | None) -> str:
    """A style that disables every control of the panels except the tabs (and one button, by its id)."""
    keep = f":not([id='{keep_uuid}'])" if keep_uuid else ""
    controls = ("button:not([role=tab])", "input", "textarea", ".mantine-Slider-root", ".mantine-Checkbox-root",
                ".mantine-SegmentedControl-root")
    selector = ", ".join(f".mantine-ScrollArea-content {c}{keep}" for c in controls)
    return f"<style>{selector} {{ pointer-events: none !important; opacity: 0.45 !important; }}</style>"


@dataclass
class TabPanel:
    """The client-scoped widgets of one tab."""

    client: viser.ClientHandle
    role: str | None = None
    handles: list[Any] = field(default_factory=list)
    take: Any = None
    """The "Take control" button (single-operator mode, while another tab steers)."""
    answer: Any = None
    """The "Hand over" / "Keep control" buttons of a pending request (on the tab that steers)."""
    links: Any = None
    """The operator's "Show links" / "Rotate tokens" buttons (when tokens are in use)."""
    sessions: Any = None
    """The stored sessions' names, for a tab that cannot open the Sessions dropdown."""


class SharingPanel:
    """The sharing widgets of every connected tab, and the audit block of the Status tab."""

    def __init__(self, sharing: Sharing, gui: viser.GuiApi, status_tab: viser.GuiTabHandle,
                 sessions_tab: viser.GuiTabHandle, session_names: Callable[[], Sequence[str]]) -> None:
        self._sharing = sharing
        self._sessions_tab = sessions_tab
        self._session_names = session_names
        self._lock = threading.RLock()
        self._tabs: dict[int, TabPanel] = {}
        with status_tab:
            self.audit_text = gui.add_markdown(audit_markdown(sharing.audit.events()))
        sharing.audit.on_record(lambda _: self._show_audit())

    def _show_audit(self) -> None:
        self.audit_text.content = audit_markdown(self._sharing.audit.events())

    def refresh(self) -> None:
        """Keep the session list of the tabs that do not steer up to date (called by the render loop)."""
        text = self._sessions_markdown()
        with self._lock:
            for tab in self._tabs.values():
                if tab.sessions is not None and tab.sessions.content != text:
                    tab.sessions.content = text

    def _sessions_markdown(self) -> str:
        names = ", ".join(self._session_names()) or "none"
        return f"**Stored sessions** (view only): {names}"

    # ----------------------------------------------------------------- tabs coming and going

    def connected(self, client: viser.ClientHandle) -> None:
        """A new tab: claim control if it may (single-operator mode) and show its role."""
        with self._lock:
            self._sharing.access.claim(client.client_id, self._sharing.connection(client.client_id))
            self._tabs[client.client_id] = TabPanel(client)
            self._show(client.client_id)

    def disconnected(self, client: viser.ClientHandle) -> None:
        """A tab closed: if it held control, the next operator tab gets it."""
        with self._lock:
            self._tabs.pop(client.client_id, None)
            access = self._sharing.access
            if access.holder == client.client_id:
                access.holder = None
                waiting = sorted(i for i in self._tabs if self._sharing.role(i) == WAITING)
                if waiting:
                    access.claim(waiting[0], self._sharing.connection(waiting[0]))
                    self._show(waiting[0])

    # ----------------------------------------------------------------- one tab's widgets

    def _show(self, client_id: int) -> None:
        """(Re)build a tab's widgets for its current role."""
        tab = self._tabs.get(client_id)
        if tab is None:
            return
        access = self._sharing.access
        if not (access.required or access.single_operator):
            return  # a private console (loopback, no tokens): every tab steers and nothing needs saying
        role = self._sharing.role(client_id)
        if role == tab.role and tab.handles:
            return
        for handle in tab.handles:
            handle.remove()
        tab.role, tab.handles, tab.take, tab.links, tab.sessions = role, [], None, None, None
        gui = tab.client.gui
        banner = gui.add_markdown("")  # its text is set last: once a tab shows its role, the rest is there
        tab.handles.append(banner)
        keep = None
        if role == WAITING:
            take = gui.add_button("Take control", icon=viser.Icon.HAND_GRAB)
            take.on_click(lambda _: self._ask_for_control(client_id))
            tab.handles.append(take)
            tab.take = take
            keep = viser_hooks.handle_uuid(take)
        if role != OPERATOR:
            tab.handles.append(gui.add_html(read_only_style(keep)))
            with self._sessions_tab:
                tab.sessions = gui.add_markdown(self._sessions_markdown())
            tab.handles.append(tab.sessions)
        elif access.required:
            links = gui.add_button_group("Links", ("Show links", "Rotate tokens"))
            links.on_click(lambda event: self._links(client_id, event.target.value))
            tab.handles.append(links)
            tab.links = links
        banner.content = ROLE_TEXT.get(role or "", "**Not connected**")

    def _links(self, client_id: int, button: str) -> None:
        tab = self._tabs.get(client_id)
        if tab is None or self._sharing.role(client_id) != OPERATOR:
            return
        if button == "Rotate tokens":
            self._sharing.rotate(keep_client=client_id)
            self._sharing.record(tab.client, "rotated the access tokens (old links no longer work)")
        self._notify_links(tab.client, "New links" if button == "Rotate tokens" else "Links to this console")

    def _notify_links(self, client: viser.ClientHandle, title: str) -> None:
        """Show the operator and observer links to this tab only (never broadcast, never logged)."""
        access = self._sharing.access
        connection = self._sharing.connection(client.client_id)
        host = None if connection is None else connection.request.headers.get("Host", "").rsplit(":", 1)[0] or None
        body = f"Operator (steers): {access.link(OPERATOR, host)}\n\nObserver (watches): {access.link(OBSERVER, host)}"
        client.add_notification(title, body, auto_close_seconds=None, with_close_button=True)

    # ----------------------------------------------------------------- hand-over (single-operator mode)

    def _ask_for_control(self, client_id: int) -> None:
        with self._lock:
            asker = self._tabs.get(client_id)
            access = self._sharing.access
            if asker is None or self._sharing.role(client_id) != WAITING:
                return
            holder = self._tabs.get(access.holder) if access.holder is not None else None
            if holder is None:
                access.holder = client_id
                self._sharing.record(asker.client, "took control (nobody held it)")
                self._show(client_id)
                return
            actor = self._sharing.actor(client_id)
            with holder.client.gui.add_modal("Hand over control?") as modal:
                holder.client.gui.add_markdown(f"Client {actor.client} ({actor.address}) asks to take control.")
                answer = holder.client.gui.add_button_group("Answer", ("Hand over", "Keep control"))
            answer.on_click(lambda event: self._answer(modal, holder, client_id, event.target.value))
            holder.answer = answer

    def _answer(self, modal: Any, holder: TabPanel, asker_id: int, button: str) -> None:
        modal.close()
        with self._lock:
            holder.answer = None
            access = self._sharing.access
            asker = self._tabs.get(asker_id)
            if button != "Hand over" or asker is None or access.holder != holder.client.client_id:
                if asker is not None:
                    asker.client.add_notification("Control", "The operator kept control.", auto_close_seconds=5.0)
                return
            self._sharing.record(holder.client, f"handed control to client {asker_id}")
            access.holder = asker_id
            self._show(holder.client.client_id)
            self._show(asker_id)
