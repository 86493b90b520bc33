"""The Calibrate tab: the f_kin calibration and zero-offset wizards, saved calibrations, the active one.

The wizard shows the current step (instruction, what the system does, status), a progress bar,
a live plot of the data being collected and, once there is a result, f_bar - f_ideal against the
simulated plant's true f_kin (labelled as simulation truth). A worker thread moves the machine
steps in short slices under the tab's own lock; the live run in the scene is never touched.
The procedures run on the LIMS elbow with the live run's truth and non-idealities, when the live
run is a LIMS elbow run.
"""

from __future__ import annotations

import sys
import threading
import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import viser
import viser.uplot as uplot

from cdm_console.calibration import store
from cdm_console.calibration.fkin_fit import CalibrationError
from cdm_console.calibration.fkin_procedure import FkinCalibration
from cdm_console.calibration.params import FKIN_PARAMS
from cdm_console.calibration.procedure import ABORTED, ACTIVE, FAILED, FINISHED, Procedure
from cdm_console.calibration.rig import PROCEDURE_SET, Rig
from cdm_console.calibration.truth_check import truth_curve_mm
from cdm_console.calibration.zero_offset_procedure import ZeroOffsetCalibration
from cdm_console.console.folders import filled_folder
from cdm_console.console.guard import guarded
from cdm_console.console.runtime import Runtime
from cdm_console.console.typed_value import typed_number
from cdm_console.kits.lims_elbow import KIT
from cdm_console.params import ParamError
from cdm_console.sim.simulation import PlotSpec, Snapshot

Refuse = Callable[[str, viser.ClientHandle | None], None]
Report = Callable[[str], None]
PROCEDURES = ("f_kin calibration", "Zero offset")
RIG_GROUPS = ("plant truth", "non-idealities", "cable loop", "integration")
NONE = "(none)"
RIG_ROBOT = KIT.name
"""The robot the wizard calibrates: its rig is drawn in that robot's 3D view."""
CONTROL_DT_S = 1e-3
"""The LIMS elbow's joint-loop period: one procedure tick."""
LOAD = next(p for p in FKIN_PARAMS if p.name == "known_load_kg")
"""The known load the operator types on the wizard's load step (its bounds are the parameter's)."""


class CalibrateTab:
    """Widgets, callbacks and the worker thread of the calibration wizard."""

    def __init__(self, gui: viser.GuiApi, container: viser.GuiTabHandle, runtime: Runtime, refuse: Refuse,
                 report: Report, *, root: str | Path | None = None, ticks_per_slice: int = 250) -> None:
        self._runtime, self._refuse, self._report, self._root = runtime, refuse, report, root
        self._slice = ticks_per_slice
        self._lock = threading.RLock()
        self.procedure: FkinCalibration | ZeroOffsetCalibration | None = None
        self._shown_key: tuple[Any, ...] = ()
        self._quiet = False
        with container:
            self.elsewhere_md = gui.add_markdown(f"Calibration is offered for the LIMS elbow (`{KIT.name}`) only: "
                                                 "choose it in the Run tab to calibrate.", visible=False)
            self.active_md = gui.add_markdown("")
            self.live_choice = gui.add_dropdown("Live run uses", ("none",), hint="The live run's controller "
                                                "knowledge: ideal, plant truth (oracle), the active or a saved one")
            with filled_folder(gui, "Wizard") as self._wizard:
                self.choice = gui.add_dropdown("Procedure", PROCEDURES)
                self.real_time = gui.add_checkbox("Real-time motions", True,
                                                  hint="Run the slow motion tests and pushes at the rig's pace "
                                                       "(off: as fast as the simulation goes)")
                self.start_button = gui.add_button("Start", icon=viser.Icon.PLAYER_PLAY)
                self.step_md = gui.add_markdown("No procedure running. Choose one and press **Start**.")
                self.progress = gui.add_progress_bar(0.0, animated=False)
                with gui.add_form(None) as self.load_form:  # Enter (or Next) hands the typed text to the server
                    self.load_input = gui.add_text("Known load (kg)", f"{LOAD.default:g}", disabled=True,
                                                   hint=f"{LOAD.description}; Enter or Next applies it")
                self.next_button = gui.add_button("Next", icon=viser.Icon.ARROW_RIGHT, disabled=True)
                self.back_button = gui.add_button("Back", icon=viser.Icon.ARROW_LEFT, disabled=True)
                self.retry_button = gui.add_button("Retry", icon=viser.Icon.REFRESH, disabled=True)
                self.abort_button = gui.add_button("Abort", icon=viser.Icon.X, color="red", disabled=True)
                self.use_button = gui.add_button("Use it in the live run", icon=viser.Icon.PLAYER_PLAY, visible=False,
                                                 hint="Rebuild the live run with the calibration just saved")
                self.live = gui.add_uplot(_empty(3), _series("t [s]", "θ [deg]", "q_m [rad]"), title="Data collected",
                                          scales=_scales(), axes=_axes(), height=180, padding=TOP_ROOM)
                self.result = gui.add_uplot(_empty(3), _series("θ [deg]", "calibrated − ideal [mm]",
                                                               "simulation truth: true − ideal [mm]", dual=False),
                                            title="f_kin against the ideal (cable length)", scales=_scales(),
                                            height=180, padding=TOP_ROOM)
            with filled_folder(gui, "Saved calibrations") as self._saved_folder:
                self.saved = gui.add_dropdown("Calibration", (NONE,))
                self.saved_md = gui.add_markdown("")
                self.activate_button = gui.add_button("Activate")
                self.rollback_button = gui.add_button("Roll back")
        self.start_button.on_click(self._guarded(lambda _: self.start(self.choice.value)))
        self.next_button.on_click(self._guarded(lambda _: self._advance()))
        self.back_button.on_click(self._guarded(lambda _: self._act(Procedure.back)))
        self.retry_button.on_click(self._guarded(lambda _: self._act(Procedure.retry)))
        self.abort_button.on_click(self._guarded(lambda _: self._act(Procedure.abort)))
        self.use_button.on_click(self._guarded(lambda _: self.use_saved()))
        self.load_form.on_submit(self._guarded(lambda _: self._enter_load()))
        self.saved.on_update(self._guarded(lambda _: self._show_saved()))
        self.live_choice.on_update(self._guarded(lambda _: self._use_in_live_run()))
        self.activate_button.on_click(self._guarded(lambda _: self._manage(self.saved.value)))
        self.rollback_button.on_click(self._guarded(lambda _: self._manage(None)))
        self._stop = threading.Event()
        self.refresh_saved()
        self._thread = threading.Thread(target=self._work_loop, name="cdm-calibration", daemon=True)
        self._thread.start()

    # ----------------------------------------------------------------- commands

    def start(self, which: str) -> None:
        """Begin a procedure (replacing one that is not running any more)."""
        with self._lock:
            if self.procedure is not None and self.procedure.state == ACTIVE:
                raise CalibrationError("a procedure is in progress: finish or abort it first")
            rig = Rig(KIT, self._live_overrides())
            if which == PROCEDURES[0]:
                self.procedure = FkinCalibration(rig, root=self._root)
                self.load_input.value = f"{self.procedure.params['known_load_kg']:g}"
            else:
                self.procedure = ZeroOffsetCalibration(rig, "latest", root=self._root)
            self._report(f"Calibration: {which} started")
            self.refresh()

    def follow(self, robot: str) -> None:
        """Show the wizard and the saved calibrations for the LIMS elbow only; say so for any other robot."""
        lims = robot == KIT.name
        for handle in (self.active_md, self.live_choice, self._wizard, self._saved_folder):
            handle.visible = lims
        self.elsewhere_md.visible = not lims

    def rig(self) -> tuple[int, Snapshot, tuple[PlotSpec, ...]] | None:
        """The rig the current step drives, while a procedure moves it: (its id, its frame, its plots).

        None when no procedure is active or its step moves nothing (an operator step, a fit).
        """
        with self._lock:
            p = self.procedure
            sim = getattr(getattr(p.current, "motion", None), "sim", None) if p is not None else None
            if p is None or p.state != ACTIVE or sim is None or not sim.recorder.length:
                return None
            return id(sim), sim.snapshot(), sim.plot_specs()

    def stop(self) -> None:
        """Stop the worker thread."""
        self._stop.set()
        self._thread.join(timeout=5.0)

    def _act(self, action: Callable[[Procedure], None]) -> None:
        with self._lock:
            if self.procedure is None:
                raise CalibrationError("no procedure running")
            action(self.procedure)
            if self.procedure.state == FINISHED and self.procedure.result:
                self._report(f"Calibration **{self.procedure.result['id']}** saved and active")
                self.refresh_saved()
            self.refresh()

    def use_saved(self) -> None:
        """Let the live run's controller use the calibration the wizard just saved."""
        with self._lock:
            p = self.procedure
            if p is None or p.state != FINISHED or not p.result:
                raise CalibrationError("no calibration was just saved")
            saved = str(p.result["id"])
        self.live_choice.value = saved  # runs `_use_in_live_run`, as the operator's choice would
        self.refresh()

    def _advance(self) -> None:
        """Next: the load typed on the step that asks for it is applied first (refused, nothing advances)."""
        with self._lock:
            self._enter_load()
            self._act(Procedure.advance)

    def _enter_load(self) -> None:
        """Apply the known load typed, on the step that asks for it; garbage is refused quoting it."""
        with self._lock:
            p = self.procedure
            if p is not None and p.state == ACTIVE and "known_load_kg" in p.current.inputs:
                p.set_input("known_load_kg", typed_number(self.load_input, LOAD, p.params["known_load_kg"]))
                self.refresh()

    def _manage(self, calibration_id: str | None) -> None:
        with self._lock:
            if calibration_id is None:
                chosen = store.rollback(KIT.name, root=self._root)
            elif calibration_id == NONE:
                raise CalibrationError("choose a calibration to activate")
            else:
                store.set_active(KIT.name, calibration_id, root=self._root)
                chosen = calibration_id
            self._report(f"Active calibration: **{chosen}**")
            self.refresh_saved()

    def _use_in_live_run(self) -> None:
        """Rebuild the live LIMS run with the chosen knowledge (the operator's changed parameters are kept)."""
        if self._quiet:
            return
        choice = self.live_choice.value
        previous = self._runtime.calibrations.get(KIT.name, "none")
        self._runtime.calibrations[KIT.name] = choice
        try:
            with self._runtime.lock:
                spec = self._runtime.spec
            if spec is not None and spec.robot == KIT.name:
                self._runtime.switch()
        except CalibrationError:
            self._runtime.calibrations[KIT.name] = previous
            raise
        finally:
            self.refresh_saved()
        self._report(f"Live run rebuilt with calibration **{choice}**")

    def _guarded(self, action: Callable[[viser.GuiEvent], object]) -> Callable[[viser.GuiEvent], None]:
        return guarded(action, self._refuse, what="That calibration action", refusals=(CalibrationError, ParamError))

    def _live_overrides(self) -> dict[str, Any]:
        """The live LIMS run's changed truth, non-idealities and drive gains (nothing for another robot)."""
        with self._runtime.lock:
            sim, spec = self._runtime.sim, self._runtime.spec
            if sim is None or spec is None or spec.robot != KIT.name:
                return {}
            changed = self._runtime.changed_params()
            groups = {name: sim.params.declaration(name).group for name in changed}
        return {name: value for name, value in changed.items()
                if groups[name] in RIG_GROUPS and name not in PROCEDURE_SET}

    # ----------------------------------------------------------------- worker and drawing

    def _ticks_due(self, since: float) -> int:
        """Control ticks to run now: a slice, or at real-time pace the ticks the wall clock has allowed."""
        if not self.real_time.value:
            return self._slice
        return min(self._slice, max(1, round((time.monotonic() - since) / CONTROL_DT_S)))

    def _work_loop(self) -> None:
        """Move machine steps; redraw 10 times a second while they move, and once when they stop."""
        last, busy, worked_at = 0.0, False, time.monotonic()
        while not self._stop.is_set():
            was_busy, busy = busy, False
            try:
                with self._lock:
                    p = self.procedure
                    if p is not None and p.state == ACTIVE and not p.current.operator and not p.current.ready(p):
                        p.work(self._ticks_due(worked_at if was_busy else time.monotonic()))
                        busy = True
                    worked_at = time.monotonic()
                    if (busy and time.monotonic() - last > 0.1) or (was_busy and not busy):
                        self.refresh()
                        last = time.monotonic()
            except Exception:  # a crashing step aborts the procedure; the saved calibrations are untouched
                traceback.print_exc(file=sys.stderr)
                with self._lock:
                    if self.procedure is not None:
                        self.procedure.abort()
                self._report(f"**⚠ Calibration aborted:** {traceback.format_exc(limit=1).splitlines()[-1]}")
            self._stop.wait((0.01 if self.real_time.value else 0.001) if busy else 0.05)

    def refresh(self) -> None:
        """Redraw the wizard from the procedure's state (cheap when nothing changed)."""
        with self._lock:
            p = self.procedure
            if p is None:
                return
            view = p.view()
            # Buttons first, the step's text last: a browser that sees the new step sees its buttons too.
            self.next_button.disabled = not view.ready
            self.next_button.label = "Save" if view.key == "save" else "Next"
            self.back_button.disabled = view.state in (FINISHED, ABORTED) or view.index == 0
            self.retry_button.disabled = view.state != FAILED
            self.abort_button.disabled = view.state not in (ACTIVE, FAILED)
            saved = p.result.get("id") if view.state == FINISHED and p.result else None
            self.use_button.visible = saved is not None and self._runtime.calibrations.get(KIT.name) != saved
            self.load_input.disabled = view.state != ACTIVE or "known_load_kg" not in [i.name for i in view.inputs]
            self.progress.value = round(100.0 * view.progress, 1)
            self.step_md.content = _step_text(p, view)
            self._draw_live(p)
            self._draw_result(p, view.key)

    def _draw_live(self, p: Procedure) -> None:
        data = p.current.data()
        if "t" not in data or data["t"].size < 2:
            return
        other = "q_m_rad" if "q_m_rad" in data else "u_nm"
        label = "q_m [rad]" if other == "q_m_rad" else "u [N·m]"
        if self.live.series[2]["label"] != label:
            self.live.series = _series("t [s]", "θ [deg]", label)
        step = max(1, data["t"].size // 500)
        self.live.data = (data["t"][::step], data["theta_deg"][::step], data[other][::step])

    def _draw_result(self, p: FkinCalibration | ZeroOffsetCalibration, key: str) -> None:
        kinematics = _result_kinematics(p)
        shown = (id(p), key, None if kinematics is None else kinematics.offset_rad)
        if kinematics is None or shown == self._shown_key:
            return
        self._shown_key = shown
        thetas = kinematics.grid_rad
        fitted = np.array([1e3 * p.ideal.rho_m * kinematics.correction(float(t)) for t in thetas])
        truth = truth_curve_mm(p.rig.params(), p.rig.kit.description, thetas)
        self.result.data = (np.degrees(thetas), fitted, truth)

    def refresh_saved(self) -> None:
        """The list of saved calibrations and the active one."""
        saved = store.list_calibrations(KIT.name, root=self._root)
        active = store.active_id(KIT.name, root=self._root)
        options = tuple(c.id for c in reversed(saved)) or (NONE,)
        self._quiet = True
        try:
            self.saved.options = options
            self.saved.value = active if active in options else options[0]
            self.live_choice.options = ("none", "oracle", *(("latest", *options) if saved else ()))
            self.live_choice.value = self._runtime.calibrations.get(KIT.name, "none")
        finally:
            self._quiet = False
        live = "—"
        with self._runtime.lock:
            if self._runtime.sim is not None:
                live = str(self._runtime.sim.metadata().get("calibration"))
        never = store.never_activated(KIT.name, root=self._root)
        warning = "".join(f"  \n⚠ `{c}` was saved but never activated (the save was interrupted): activate it "
                          "to use it" for c in never)
        self.active_md.content = (f"**Active calibration:** `{active or 'none saved'}` · the live run's controller "
                                  f"uses: `{live}`{warning}")
        self._show_saved()

    def _show_saved(self) -> None:
        if self.saved.value == NONE:
            self.saved_md.content = "No calibration saved yet."
            return
        s = store.load(KIT.name, self.saved.value, root=self._root).summary
        truth = s.get("simulation_truth") or {}
        self.saved_md.content = (
            f"{s['procedure']} · {s['created_utc']} · parent `{s.get('parent')}`  \n"
            f"offset {s['offset_mm']:+.4f} mm · simulation truth: error {truth.get('fkin_max_error_mm')} mm "
            f"(ideal {truth.get('ideal_max_error_mm')} mm)")


def _result_kinematics(p: FkinCalibration | ZeroOffsetCalibration) -> Any:
    if isinstance(p, FkinCalibration):
        return p.kinematics() if p.fit is not None else None
    return p.candidate()


def _step_text(p: Procedure, view: Any) -> str:
    lines = [f"**Step {view.index + 1} of {view.count}: {view.title}**"]
    if isinstance(p, ZeroOffsetCalibration):
        lines[0] += f" (round {p.round})"
    lines += [f"*Operator:* {view.instruction}", f"*System:* {view.system}"]
    if "known_load_kg" in [i.name for i in view.inputs]:  # what Next will use, whatever the box was left showing
        lines.append(f"*Known load used:* {p.params['known_load_kg']:g} kg")
    if view.status:
        lines.append(f"`{view.status}`")
    if view.state == FAILED:
        lines.append(f"**⚠ {view.error}** — Retry the step, go Back, or Abort.")
    elif view.state == FINISHED:
        lines.append(f"**✔ Done:** saved calibration `{p.result.get('id')}` (active).")
    elif view.state == ABORTED:
        lines.append("**Aborted:** nothing was saved; the active calibration is unchanged.")
    return "  \n".join(lines)


TOP_ROOM = (12, 8, 0, 0)
"""Chart padding (top, right, bottom, left px): room above the plot for the top tick's label."""


def _empty(n: int) -> tuple[np.ndarray, ...]:
    return tuple(np.zeros(1) for _ in range(n))


def _series(x: str, first: str, second: str, *, dual: bool = True) -> tuple[uplot.Series, ...]:
    """x and two series; `dual` puts the second on its own scale (right-hand axis)."""
    return (uplot.Series(label=x), uplot.Series(label=first, stroke="#1f77b4", width=1.5, scale="y"),
            uplot.Series(label=second, stroke="#d62728", width=1.5, scale="y2" if dual else "y"))


def _scales() -> dict[str, uplot.Scale]:
    return {"x": uplot.Scale(time=False, auto=True), "y": uplot.Scale(auto=True), "y2": uplot.Scale(auto=True)}


def _axes() -> tuple[uplot.Axis, ...]:
    return (uplot.Axis(), uplot.Axis(scale="y"), uplot.Axis(scale="y2", side=1))
