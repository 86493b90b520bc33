"""The console application: one viser server, one runtime, the panels, and the loop that draws.

The app owns the render loop (mjviser style): at a fixed rate it commits slider values that came
to rest, and — only when the runtime's version moved (the dirty flag) — copies the latest frame
and plot windows under the runtime's lock and draws them outside it. Physics runs in the
runtime's own thread and never waits for drawing.
"""

from __future__ import annotations

import contextlib
import socket
import sys
import threading
import time
import traceback
from collections.abc import Callable, Mapping

import viser

from cdm_console.console.access import OBSERVER, OPERATOR, AccessControl, url_host
from cdm_console.console.calibrate_tab import RIG_ROBOT, CalibrateTab
from cdm_console.console.framing import frame_camera
from cdm_console.console.guard import guarded
from cdm_console.console.labels import label_of
from cdm_console.console.panels.charts import ChartsPanel
from cdm_console.console.panels.header import HeaderPanel
from cdm_console.console.panels.presets import PresetsPanel
from cdm_console.console.panels.run import RunPanel
from cdm_console.console.panels.status import StatusPanel, ViewStats
from cdm_console.console.panels.tune import TunePanel
from cdm_console.console.plots import ChartData
from cdm_console.console.rig_view import BACK, SHOWING, RigView
from cdm_console.console.runtime import Runtime
from cdm_console.console.scene import RobotScene, urdf_path
from cdm_console.console.sessions_tab import NONE, SessionsTab
from cdm_console.console.settings import console_settings
from cdm_console.console.sharing import Sharing
from cdm_console.console.sharing_panel import SharingPanel
from cdm_console.console.studies_tab import StudiesTab
from cdm_console.registry import RobotKit, get_kit, robot_names
from cdm_console.sim.simulation import Snapshot

CONTROL_WIDTH_PX = 460
"""The control panel's width: its seven tabs on one row (they need about 435 px)."""
PLOTS_WIDTH_PX = 400
"""The live plots' panel: with the control panel, it leaves a 1280 px window the 3D view it had before."""


class RateMeter:
    """Events per second over the last full second."""

    def __init__(self) -> None:
        self.hz = 0.0
        self._count = 0
        self._since = time.monotonic()

    def tick(self) -> None:
        """Count one event."""
        self._count += 1
        now = time.monotonic()
        if now - self._since >= 1.0:
            self.hz = self._count / (now - self._since)
            self._count, self._since = 0, now


class ConsoleApp:
    """The operator console; `start()` returns at once, `stop()` shuts everything down."""

    def __init__(
        self,
        robot: str = "lims_elbow",
        *,
        host: str = "127.0.0.1",
        port: int = 8080,
        experiment: str | None = None,
        controller: str | None = None,
        kit_loader: Callable[[str], RobotKit] = get_kit,
        robots: list[str] | None = None,
        render_hz: float = 40.0,
        apply_interval_s: float = 0.05,
        start_paused: bool = False,
        access: AccessControl | None = None,
    ) -> None:
        self.robot, self.host, self.requested_port = robot, host, port
        self._experiment, self._controller = experiment, controller
        self._robots = robots or robot_names()
        self._render_period_s = 1.0 / render_hz
        self._apply_interval_s = apply_interval_s
        self.runtime = Runtime(kit_loader)
        self.runtime.paused = start_paused
        self.runtime.loop_at_end = True  # a newcomer opening the page a minute later still sees the robot move
        self.settings = console_settings()
        self.sharing = Sharing(access or AccessControl(host))
        self.scene_rate, self.plot_rate = RateMeter(), RateMeter()
        self.server: viser.ViserServer | None = None
        self.scene: RobotScene | None = None
        self._scene_robot = ""
        self._layout = -1
        self._epoch = -1
        self._scene_lock = threading.Lock()
        self._drawn: tuple[int, object] = (-1, None)
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._last_status = 0.0
        self.frames = 0
        """Render-loop passes so far, drawn or not (nothing is drawn while no tab is open)."""
        self.sessions: SessionsTab | None = None
        self.calibrate: CalibrateTab | None = None
        self.rig_view: RigView | None = None
        self.studies: StudiesTab | None = None

    # ----------------------------------------------------------------- lifecycle

    def start(self) -> ConsoleApp:
        """Build the run, open the server, start the sim thread and the render loop."""
        self.runtime.load(self.robot, self._experiment, self._controller)
        self.server = self.sharing.start_server(
            lambda: viser.ViserServer(host=self.host, port=self.requested_port, label="cdm-console", verbose=False))
        self._build_gui(self.server)
        self._frame()
        self.runtime.start()
        self._thread = threading.Thread(target=self._loop, name="cdm-render", daemon=True)
        self._thread.start()
        return self

    def stop(self) -> None:
        """Stop drawing, stop the sim, close the server."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
        if self.sessions is not None:
            self.sessions.close()
        if self.calibrate is not None:
            self.calibrate.stop()
        if self.studies is not None:
            self.studies.close()
        self.runtime.stop()
        if self.server is not None:
            self.server.stop()

    @property
    def port(self) -> int:
        """The port actually bound (viser moves on when the requested one is busy)."""
        assert self.server is not None
        return self.server.get_port()

    @property
    def url(self) -> str:
        """Where to point a browser."""
        return f"http://{url_host(self.host)}:{self.port}"

    def view_stats(self) -> ViewStats:
        """Measured scene and plot update rates and the number of open tabs."""
        clients = 0 if self.server is None else len(self.server.get_clients())
        return ViewStats(self.scene_rate.hz, self.plot_rate.hz, clients)

    # ----------------------------------------------------------------- GUI

    def _build_gui(self, server: viser.ViserServer) -> None:
        gui = server.gui
        gui.configure_theme(show_share_button=False, brand_color=(40, 110, 210), control_width="large")
        gui.main_panel.dock_left()
        gui.main_panel.set_width(CONTROL_WIDTH_PX)
        gui.add_markdown("**cdm-console** — cable-driven manipulator operator console")
        self.header = HeaderPanel(gui)
        tabs = gui.add_tab_group()
        # Words only, in a panel wide enough for the seven of them on one row (viser's "large" grows with the window).
        run_tab, tune_tab, presets_tab, sessions_tab, calibrate_tab, studies_tab, status_tab = (
            tabs.add_tab(name) for name in ("Run", "Tune", "Presets", "Sessions", "Calibrate", "Studies", "Status"))
        with run_tab:
            self.run_panel = RunPanel(gui, self.runtime, self._robots, self.settings, self.refuse, self.report,
                                      apply_interval_s=self._apply_interval_s)
            self.run_panel.show_links.on_update(guarded(self._show_links, self.refuse, what="Show links"))
            self._disturb = gui.add_markdown("")
        self.tune = TunePanel(gui, tune_tab, self.runtime, self.refuse, self.report,
                              apply_interval_s=self._apply_interval_s, sharing=self.sharing)
        self.presets = PresetsPanel(gui, presets_tab, self.runtime, self.report, self.refuse)
        self.sessions = SessionsTab(gui, sessions_tab, self.runtime, self.refuse, self.report)
        self.sharing.detail(self.sessions.actions, lambda _: f"session {self.sessions.choice.value}")
        self.calibrate = CalibrateTab(gui, calibrate_tab, self.runtime, self.refuse, self.report)
        self.rig_view = RigView(self.calibrate.rig)
        self.studies = StudiesTab(gui, studies_tab, self.runtime, self.refuse, self.report, sharing=self.sharing)
        self.sharing.detail(self.studies.stored_actions, lambda _: f"study {self.studies.stored.value}")
        with status_tab:
            self.status = StatusPanel(gui)
        self.sharing_panel = SharingPanel(self.sharing, gui, status_tab, sessions_tab,
                                          lambda: [n for n in self.sessions.choice.options if n != NONE])
        server.on_client_connect(self.sharing_panel.connected)
        server.on_client_disconnect(self.sharing_panel.disconnected)
        plots_window = gui.add_panel()
        self.charts = ChartsPanel(gui, plots_window.add_tab("Live plots", viser.Icon.CHART_LINE), self.settings,
                                  self.refuse, apply_interval_s=self._apply_interval_s)
        plots_window.dock_right()
        plots_window.set_width(PLOTS_WIDTH_PX)

    def _show_links(self, event: viser.GuiEvent) -> None:
        with self._scene_lock:  # not while the render thread replaces the scene (a robot switch)
            if self.scene is not None:
                self.scene.show_links(bool(event.target.value))

    def refuse(self, message: str, client: viser.ClientHandle | None) -> None:
        """Show a refused value on the notice line, and as a notification to the tab that typed it."""
        self.report(f"**⚠ {message}**")
        if client is not None:
            client.add_notification("Not done", message, color="red", auto_close_seconds=8.0)

    def report(self, text: str) -> None:
        """Put a message on the notice line (empty clears it)."""
        self.header.show_notice(text)

    def _rebuild(self) -> None:
        """A new run was built: replace what depends on it (and the scene if the robot changed)."""
        runtime = self.runtime
        assert self.server is not None and runtime.kit is not None and runtime.sim is not None
        kit = runtime.kit
        if kit.name != self._scene_robot:
            with self._scene_lock:
                if self.scene is not None:
                    self.scene.remove()
                self.scene = RobotScene(self.server, urdf_path(kit), runtime.request_drag)
                self._scene_robot = kit.name
                self.scene.show_links(self.run_panel.show_links.value)
            if runtime.frame is not None:
                frame_camera(self.server, runtime.frame)
        self.tune.rebuild()
        self.presets.rebuild()
        if self.studies is not None:
            self.studies.rebuild()
        self.run_panel.refresh_choices(kit)
        if self.calibrate is not None:
            self.calibrate.follow(kit.name)
        self._disturb.content = disturb_hint(runtime.sim.params.declarations)

    # ----------------------------------------------------------------- loop

    def _loop(self) -> None:
        next_at = time.monotonic()
        while not self._stop.is_set():
            try:
                self._frame()
                self.frames += 1
            except Exception:  # drawing must never stop the console; say what broke and go on
                traceback.print_exc(file=sys.stderr)
                self.report(f"**⚠ Drawing failed:** {traceback.format_exc(limit=1).splitlines()[-1]}")
            next_at += self._render_period_s
            now = time.monotonic()
            if next_at < now - self._render_period_s:
                next_at = now  # fell behind (a rebuild): do not try to catch up
            self._stop.wait(max(0.0, next_at - now))

    def _frame(self) -> None:
        """Commit settled inputs; redraw if anything changed; refresh the text panels a few times a second."""
        self.tune.flush()
        self.run_panel.settings.flush()
        self.charts.settings.flush()
        watched = self.server is not None and bool(self.server.get_clients())
        rig_shown = self._follow_rig(watched)  # before the run's lock: the calibration's own lock never nests inside it
        runtime = self.runtime
        with runtime.lock:
            layout = runtime.layout
        if layout != self._layout:
            self._rebuild()
            self._layout = layout
        with runtime.lock:
            if runtime.layout != self._layout:
                return  # another run was built meanwhile: rebuild for it next frame
            if runtime.epoch != self._epoch and not rig_shown:
                assert runtime.sim is not None
                self.charts.rebuild(runtime.sim.plot_specs(), runtime.history, runtime.sim.param_changes())
                self._epoch = runtime.epoch
            state = (runtime.version, runtime.drag_target)
            # Nothing is drawn for nobody: a tab that opens later gets the newest frame and the whole
            # chart window at its first frame (what is not drawn stays dirty).
            dirty = (state[0] != self._drawn[0] or state[1] is not self._drawn[1]) and not rig_shown and watched
            frame = runtime.frame
            data = self.charts.collect(runtime.history, runtime.sim.param_changes()) if dirty and runtime.sim else None
        with self._one_update():
            self._draw(frame, state, data)
            self._refresh_panels()

    def _draw(self, frame: Snapshot | None, state: tuple[int, object], data: list[ChartData] | None) -> None:
        """Feed the session tab; draw the frame and the charts' data collected for it (None: nothing new)."""
        replaying = self.sessions is not None and self.sessions.frame(self.scene, self.header)
        if frame is not None and self.scene is not None and data is not None:
            if not replaying:  # while a session is replayed, the Sessions tab draws the scene
                self.scene.draw(frame, state[1])
                self.header.draw(frame)
            self.scene_rate.tick()
            self.charts.send(data)
            self.plot_rate.tick()
            self._drawn = state

    def _refresh_panels(self) -> None:
        """The text panels, a few times a second; the stop notice when the run faulted."""
        runtime = self.runtime
        now = time.monotonic()
        if now - self._last_status >= 0.25:
            self._last_status = now
            status = runtime.status()
            self.status.refresh(status, self.view_stats())
            self.header.show_clock(status)
            self.presets.refresh()
            self.sharing_panel.refresh()
            if status.fault and "Stopped" not in self.header.notice:
                with runtime.lock:
                    log = runtime.sim.param_changes() if runtime.sim is not None else []
                    changed = runtime.changed_params() if runtime.sim is not None else {}
                self.report(stopped_notice(status.fault, log[-1] if log else None, changed))


    def _one_update(self) -> contextlib.AbstractContextManager[None]:
        """The messages of one frame leave together: one wake-up of viser's sender, not one per message."""
        return contextlib.nullcontext() if self.server is None else self.server.atomic()

    def _follow_rig(self, watched: bool) -> bool:
        """While a calibration moves its rig (and the LIMS elbow is shown), draw the rig (for open tabs):
        True while it is shown."""
        rig = self.rig_view
        if rig is None:
            return False
        change = rig.update(allowed=self._scene_robot == RIG_ROBOT)
        if change == "gone":
            self._epoch, self._drawn = -1, (-1, None)  # the live run's charts and frame again
            self.report(BACK)
            return False
        if rig.frame is None:
            return False
        if change == "new":
            self.charts.rebuild(rig.specs, rig.history)
            self.report(SHOWING)
        if not watched:
            return True
        with self._one_update():
            if self.scene is not None and (self.sessions is None or self.sessions.replay is None):
                self.scene.draw(rig.frame, None)
                self.scene_rate.tick()
            self.charts.send(self.charts.collect(rig.history))
            self.plot_rate.tick()
        return True


def stopped_notice(fault: str, last_change: tuple[float, str, object] | None, changed: Mapping[str, object]) -> str:
    """Why the run stopped, the change that came before it, and the way out (restore, then reset)."""
    text = f"**⚠ Stopped:** {fault}."
    if last_change is not None:
        t, name, value = last_change
        text += f" It followed {label_of(name) or name} = {value} at t = {t:.2f} s."
    elif changed:
        text += " It ran with " + ", ".join(f"{label_of(n) or n} = {v}" for n, v in changed.items()) + "."
    if changed:
        return text + " Restore defaults in Tune (Reset keeps the changed values), then press Reset."
    return text + " Press Reset."


def disturb_hint(declared: Mapping[str, object]) -> str:
    """How to disturb this run: the drag handle always; the stick only where the run declares one."""
    stick = "; the stick obstacle and its break force are in Tune" if "stick_enabled" in declared else ""
    return f"**Disturb it:** drag the orange ball on the tip to pull it through a spring{stick}."


def serve(
    robot: str = "lims_elbow",
    host: str = "127.0.0.1",
    port: int = 8080,
    experiment: str | None = None,
    controller: str | None = None,
    access: AccessControl | None = None,
    kit_loader: Callable[[str], RobotKit] = get_kit,
) -> None:
    """Run the console until interrupted (Ctrl-C); prints the URL (with the tokens' links when they are needed).
    `kit_loader` gives the kit of each robot (`serve --robot-file` hands one reading that file)."""
    access = access or AccessControl(host)
    app = ConsoleApp(robot, host=host, port=port, experiment=experiment, controller=controller,
                     kit_loader=kit_loader, access=access).start()
    print(f"cdm-console: serving {robot} at {app.url} (Ctrl-C to stop)", flush=True)
    if access.required:
        shown = socket.gethostname() if host in ("0.0.0.0", "::") else None
        print(f"cdm-console: listening on {host}: every connection needs a token; the operator link steers, "
              "the observer link only watches (print or rotate them from the console).", file=sys.stderr)
        print(f"cdm-console: operator link: {access.link(OPERATOR, shown)}", flush=True)
        print(f"cdm-console: observer link: {access.link(OBSERVER, shown)}", flush=True)
    try:
        while True:
            time.sleep(1.0)
    except KeyboardInterrupt:
        pass
    finally:
        app.stop()
