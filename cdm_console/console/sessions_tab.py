"""The Sessions tab: record the live run, list stored sessions, replay one in the 3D scene and plots
(timeline scrubber, play/pause, speed), overlay a second one, and download exports.

The app's render loop calls `frame(scene, header)` every frame: it feeds an active recording
(`SessionWriter.update` under the runtime's lock), advances the replay clock and, while a session is
replayed, draws its recorded frame instead of the live one (and returns True so the app skips its
own draw). The tab's own lock guards its state; it is always taken before the runtime's, never after.
"""

from __future__ import annotations

import datetime as dt
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path

import viser

from cdm_console.console.change_marks import NO_CHANGES
from cdm_console.console.folders import filled_folder
from cdm_console.console.guard import guarded
from cdm_console.console.panels.header import HeaderPanel
from cdm_console.console.replay_charts import ReplayCharts
from cdm_console.console.runtime import Runtime
from cdm_console.console.scene import RobotScene
from cdm_console.sessions.exporters import export
from cdm_console.sessions.replay import SPEED_RANGE, Replay
from cdm_console.sessions.session import Session, change_line, load_session
from cdm_console.sessions.store import SessionError, remove_session, session_names
from cdm_console.sessions.writer import SessionWriter

Refuse = Callable[[str, viser.ClientHandle | None], None]
Report = Callable[[str], None]
NONE = "(none)"


def default_name(robot: str, experiment: str) -> str:
    """A fresh, valid session name: robot-experiment-UTC time."""
    return f"{robot}-{experiment}-{dt.datetime.now(dt.UTC):%Y%m%d-%H%M%S}"


SUMMARY_CHANGES = 5
"""How many of a session's latest live changes its summary lists (with who asked for each)."""


def session_summary(session: Session) -> str:
    """Markdown lines describing a stored session for the list."""
    m = session.meta
    status = "complete" if session.complete else "**incomplete** (the recorder did not close it)"
    lines = [
        f"**{session.name}** — {status}",
        f"{m.get('robot')} · {m.get('experiment')} · {m.get('controller')} · calibration {m.get('calibration')}",
        f"{session.duration_s:.2f} s of sim time, {len(session.t)} rows, {len(session.param_changes)} live changes",
    ]
    metrics = m.get("metrics") or {}
    shown = [f"{k} = {v:.4g}" for k, v in metrics.items() if isinstance(v, float)][:4]
    if shown:
        lines.append("; ".join(shown))
    lines += [change_line(c) for c in session.param_changes[-SUMMARY_CHANGES:]]
    return "  \n".join(lines)


class SessionsTab:
    """Recording, the session list, replay with scrubber and speed, overlay, and downloads."""

    def __init__(
        self,
        gui: viser.GuiApi,
        container: viser.GuiTabHandle,
        runtime: Runtime,
        refuse: Refuse,
        report: Report,
        *,
        root: str | Path | None = None,
    ) -> None:
        self._gui = gui
        self._runtime = runtime
        self._refuse = refuse
        self._report = report
        self._root = root
        self._lock = threading.RLock()
        self.writer: SessionWriter | None = None
        self._record_wall = 0.0
        self.replay: Replay | None = None
        self.overlay: Session | None = None
        self._drawn_t: float | None = None
        self._last_wall = time.monotonic()
        self._last_text = 0.0
        self._moving_slider = False
        self.charts: ReplayCharts | None = None
        with container:
            with filled_folder(gui, "Record"):
                self.name = gui.add_text("Name", "", hint="Letters, digits, '.', '_' or '-'; empty: automatic")
                self.force = gui.add_checkbox("Overwrite existing", False)
                self.record = gui.add_button("Record", icon=viser.Icon.PLAYER_RECORD, color="red")
                self.record_status = gui.add_markdown("Not recording.")
            with filled_folder(gui, "Stored sessions"):
                self.choice = gui.add_dropdown("Session", (NONE,))
                self.info = gui.add_markdown("")
                self.actions = gui.add_button_group("Actions", ("Load", "Refresh", "Delete"))
                self.overlay_choice = gui.add_dropdown("Overlay", (NONE,), hint="A second session drawn dashed")
                self.download = gui.add_button_group("Download", ("CSV", "MCAP"))
            with filled_folder(gui, "Replay") as self.replay_folder:
                self.replay_status = gui.add_markdown("No session loaded.")
                self.timeline = gui.add_slider("Time (s)", 0.0, 1.0, 0.001, 0.0, disabled=True)
                self.transport = gui.add_button_group("Playback", ("Play", "Pause", "Back to live"))
                self.speed = gui.add_slider("Speed (×)", SPEED_RANGE[0], SPEED_RANGE[1], 0.1, 1.0)
        self.record.on_click(self._guarded(lambda _: self.toggle_recording()))
        self.choice.on_update(self._guarded(lambda _: self._show_info()))
        self.actions.on_click(self._guarded(lambda event: self._act(event.target.value)))
        self.overlay_choice.on_update(self._guarded(lambda _: self._set_overlay()))
        self.download.on_click(self._guarded(lambda event: self._download(event.target.value, event.client)))
        self.timeline.on_update(self._guarded(lambda _: self._scrubbed()))
        self.transport.on_click(self._guarded(lambda event: self._transport(event.target.value)))
        self.speed.on_update(self._guarded(lambda _: self._set_speed()))
        self.refresh_list()

    # ----------------------------------------------------------------- callbacks

    def _guarded(self, action: Callable[[viser.GuiEvent], object]) -> Callable[[viser.GuiEvent], None]:
        """A widget callback running `action`; a refusal (bad name, missing session) is shown, never raised."""
        return guarded(action, self._refuse, what="That Sessions action", refusals=(SessionError, ValueError, OSError))

    def _act(self, button: str) -> None:
        if button == "Load":
            self.load(self.choice.value)
        elif button == "Refresh":
            self.refresh_list()
        else:
            self.delete(self.choice.value)

    def _transport(self, button: str) -> None:
        with self._lock:
            if button == "Back to live":
                self.leave_replay()
            elif self.replay is not None:
                self.replay.play() if button == "Play" else self.replay.pause()

    def _set_speed(self) -> None:
        with self._lock:
            if self.replay is not None:
                self.replay.set_speed(float(self.speed.value))

    def _scrubbed(self) -> None:
        """The operator moved the timeline: jump there and hold (a scrub pauses playback)."""
        if self._moving_slider:
            return
        with self._lock:
            if self.replay is not None:
                self.replay.pause()
                self.replay.seek(float(self.timeline.value))

    def _set_overlay(self) -> None:
        name = self.overlay_choice.value
        with self._lock:
            self.overlay = None if name == NONE else load_session(name, self._root).require_rows("overlay")
            self._show_charts()

    def _download(self, fmt: str, client: viser.ClientHandle | None) -> None:
        name = self.choice.value
        if name == NONE:
            raise SessionError("choose a session to download")
        data = self.export_bytes(name, fmt.lower())
        if client is not None:
            client.send_file_download(f"{name}.{fmt.lower()}", data, save_immediately=True)

    # ----------------------------------------------------------------- recording

    def toggle_recording(self) -> None:
        """Start recording the live run, or stop the recording in progress."""
        with self._lock:
            if self.writer is None:
                self.start_recording(self.name.value.strip(), force=self.force.value)
            else:
                self.stop_recording(ended_by="the operator")

    def start_recording(self, name: str = "", *, force: bool = False) -> SessionWriter:
        """Record the live run from now on as `name` (automatic if empty); refuses an existing name."""
        with self._lock:
            if self.writer is not None:
                raise SessionError(f"already recording {self.writer.path.name!r}")
            with self._runtime.lock:
                sim = self._runtime.sim
                if sim is None:
                    raise SessionError("no run to record")
                idle = self._not_advancing()
                if idle:
                    raise SessionError(f"not recording: {idle}")
                name = name or default_name(sim.robot, sim.experiment_name)
                if not force and name in session_names(root=self._root):  # said for the page, not the CLI
                    raise SessionError(f"a session called {name!r} already exists: tick 'Overwrite existing' "
                                       "to replace it, or choose another name")
                self.writer = SessionWriter.open(sim, name, root=self._root, force=force,
                                                 authors=self._runtime.change_author)
            self._record_wall = time.monotonic()
            self.record.label = "Stop recording"
            self.record.icon = viser.Icon.PLAYER_STOP
            self._report(f"● Recording session **{name}**")
            return self.writer

    def stop_recording(self, ended_by: str = "close") -> Path | None:
        """Finish the recording in progress (if any); returns its folder."""
        with self._lock:
            writer, self.writer = self.writer, None
            if writer is None:
                return None
            with self._runtime.lock:
                path = writer.close(complete=True, ended_by=ended_by)
            self.record.label = "Record"
            self.record.icon = viser.Icon.PLAYER_RECORD
            if writer.discarded:
                self.record_status.content = f"Discarded **{path.name}**: it recorded no rows (ended by {ended_by})."
                self._report(f"⚠ Session **{path.name}** discarded: the run did not advance while recording")
                self.refresh_list()
                return None
            self.record_status.content = f"Saved **{path.name}** ({writer.elapsed_s:.2f} s, ended by {ended_by})."
            self._report(f"Saved session **{path.name}**")
            self.refresh_list(select=path.name)
            return path

    def _not_advancing(self) -> str:
        """Why the live run cannot advance without a reset ('' when it can); call with the runtime's lock."""
        runtime = self._runtime
        if runtime.fault:
            return f"the run stopped ({runtime.fault}); press Reset first"
        if runtime.finished:
            return "the run has finished; press Reset or Play to start it over first"
        return ""  # a paused run may be recorded from its next Play; if it never advances, it is discarded

    def _feed_recording(self) -> None:
        """Hand the rows produced since the last frame to the writer; end it if the run was replaced."""
        writer = self.writer
        if writer is None:
            return
        with self._runtime.lock:
            replaced = self._runtime.sim is not writer.sim
            if not replaced:
                writer.update()
        if replaced or writer.closed:
            self.stop_recording("new run" if replaced else writer.meta["ended_by"])
            return
        now = time.monotonic()
        if now - self._last_text >= 0.25:
            self._last_text = now
            self.record_status.content = (
                f"● Recording **{writer.path.name}** — {writer.elapsed_s:.1f} s of sim time "
                f"({now - self._record_wall:.0f} s wall)"
            )

    # ----------------------------------------------------------------- list, load, delete

    def refresh_list(self, select: str | None = None) -> None:
        """Re-read the stored sessions into both dropdowns."""
        with self._lock:
            names = tuple(session_names(self._root)) or (NONE,)
            keep = select or self.choice.value
            self.choice.options = names
            self.choice.value = keep if keep in names else names[-1]
            overlay = self.overlay_choice.value
            self.overlay_choice.options = (NONE, *(n for n in names if n != NONE))
            self.overlay_choice.value = overlay if overlay in self.overlay_choice.options else NONE
            self._show_info()

    def _show_info(self) -> None:
        name = self.choice.value
        if name == NONE:
            self.info.content = "No sessions stored yet: press **Record**."
            return
        try:
            self.info.content = session_summary(load_session(name, self._root, times_only=True))
        except SessionError as error:
            self.info.content = f"⚠ {error}"

    def delete(self, name: str) -> None:
        """Remove a stored session (not the one being recorded or replayed)."""
        with self._lock:
            if self.writer is not None and self.writer.path.name == name:
                raise SessionError(f"session {name!r} is being recorded; stop the recording first")
            if self.replay is not None and self.replay.session.name == name:
                self.leave_replay()
            remove_session(name, self._root)
            self._report(f"Deleted session **{name}**")
            self.refresh_list()

    def load(self, name: str) -> Replay:
        """Load a session for replay: the 3D scene and the replay plots show it from its start."""
        with self._lock:
            if name == NONE:
                raise SessionError("choose a session to load")
            session = load_session(name, self._root)
            with self._runtime.lock:
                robot = self._runtime.spec.robot if self._runtime.spec else None
            if session.meta.get("robot") != robot:
                raise SessionError(
                    f"session {name!r} is of robot {session.meta.get('robot')!r}; "
                    "choose that robot in the Run tab to replay it"
                )
            self.replay = Replay(session)
            self.replay.set_speed(float(self.speed.value))
            self._moving_slider = True
            try:
                self.timeline.min = self.replay.t_start
                self.timeline.max = self.replay.t_end
                self.timeline.step = max(float(session.meta.get("control_dt", 0.001)), 1e-4)
                self.timeline.value = self.replay.t_start
            finally:
                self._moving_slider = False
            self.timeline.disabled = False
            self._show_charts()
            self._report(f"▶ Replaying session **{name}** — the 3D view shows the recording; "
                         "**Back to live** returns to the run")
            return self.replay

    def leave_replay(self) -> None:
        """Stop replaying; the scene goes back to the live run."""
        with self._lock:
            self.replay = None
            self.timeline.disabled = True
            self.replay_status.content = "No session loaded."
            self._show_charts()
            self._report("")
        with self._runtime.lock:
            self._runtime.version += 1  # what is drawn changes back to the live frame

    def export_bytes(self, name: str, fmt: str) -> bytes:
        """A stored session exported as CSV or MCAP, as the bytes a download sends."""
        session = load_session(name, self._root)
        with tempfile.TemporaryDirectory() as folder:
            out = Path(folder) / f"{name}.{fmt}"
            export(session, fmt, out)
            return out.read_bytes()

    def _show_charts(self) -> None:
        """Replace the replay charts with those of the loaded session (and overlay), or none."""
        if self.charts is not None:
            self.charts.remove()
            self.charts = None
        if self.replay is not None:
            self.charts = ReplayCharts(self._gui, self.replay_folder, self.replay.session, self.overlay)
        self._drawn_t = None

    # ----------------------------------------------------------------- per frame

    def frame(self, scene: RobotScene | None, header: HeaderPanel) -> bool:
        """Feed the recording; advance and draw the replay. True when the replay drew the scene."""
        with self._lock:
            now = time.monotonic()
            wall_dt, self._last_wall = now - self._last_wall, now
            self._feed_recording()
            replay = self.replay
            if replay is None or scene is None:
                return False
            playing = replay.playing
            t = replay.advance(wall_dt)
            if t == self._drawn_t:
                return True
            snapshot = replay.snapshot(t)
            if snapshot is not None:
                scene.draw(snapshot, None)
                header.draw(snapshot)
            if playing:
                self._moving_slider = True
                try:
                    self.timeline.value = t
                finally:
                    self._moving_slider = False
            if self.charts is not None:
                self.charts.send(t - replay.t_start)
            state = "playing" if replay.playing else "paused"
            marked = "" if self.charts is None or self.charts.newest == NO_CHANGES else \
                f"  \n*Marked: {self.charts.newest}*"
            self.replay_status.content = (
                f"**{replay.session.name}** — t = {t:.3f} s of {replay.t_start:.2f}–{replay.t_end:.2f} s, "
                f"{state} at {replay.speed:g}×{marked}"
            )
            self._drawn_t = t
            return True

    def close(self) -> None:
        """End an active recording (the console is shutting down)."""
        self.stop_recording("console stopped")
