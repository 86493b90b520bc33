"""The Studies tab: grid, Monte-Carlo or tuning studies of the live run's parameters, in the background.

The study runs on a Dask cluster in its own thread (a LocalCluster leaving one core to the live run,
or the scheduler typed in), so the live run keeps its pace. As rows arrive the progress bar, the
cell table and the heatmap (or histogram, or tuning history) fill in; a "Load a cell" button puts
that cell's values (or the tuning's best point) into the live run. Tuning takes each chosen
parameter's range as LOW:HIGH. Stored studies can be reopened, and their cells loaded the same way.
"""

from __future__ import annotations

import datetime as dt
import os
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import viser
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from cdm_console.console.runtime import Runtime
from cdm_console.console.sharing import Sharing
from cdm_console.console.typed_value import typed_number
from cdm_console.params import Param, ParamError
from cdm_console.studies import store
from cdm_console.studies.grid import GridView, grid_view
from cdm_console.studies.report import figures
from cdm_console.studies.spec import (
    Axis,
    Constraint,
    StudyError,
    StudySpec,
    Tuning,
    axis_values,
    parse_gain,
    validated,
)
from cdm_console.studies.summary import objective_of, summarise, varied_names

Refuse = Callable[[str, viser.ClientHandle | None], None]
Report = Callable[[str], None]
NONE = "(none)"
#: The launch buttons and the kind of study each starts.
KIND_OF = {"Grid": "grid", "Monte-Carlo": "mc", "Tune": "tune"}
DRAWS = Param("draws", 20, low=1, high=10_000, integer=True, description="Runs a Monte-Carlo study draws")
"""The Monte-Carlo draws typed in the form (parsed here, so garbage is refused as typed)."""
BUDGET = Param("budget", 40, low=1, high=10_000, integer=True, description="Runs a tuning study may spend")
"""The tuning budget typed in the form."""
#: Least wall time between two redraws of the figure while rows arrive (the last one always draws).
REDRAW_S = 0.5


def render(fig: Figure) -> np.ndarray:
    """A matplotlib figure as an (H, W, 3) uint8 image."""
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].copy()


def cell_table(view: GridView, objective: str) -> str:
    """The grid as a markdown table of the objective ('…' not run yet, the status where a run failed)."""
    def cell(iy: int, ix: int) -> str:
        status = view.status[iy, ix]
        if status == "":
            return "…"
        if status != "ok":
            return status
        mark = "" if view.acceptable[iy, ix] else " ✗"
        return f"{view.objective[iy, ix]:.4g}{mark}"

    head = f"| {view.y_name or objective} \\ {view.x_name} | " + " | ".join(f"{v:g}" for v in view.x_values) + " |"
    rule = "|---" * (len(view.x_values) + 1) + "|"
    body = [f"| {'' if y is None else format(y, 'g')} | " + " | ".join(cell(iy, ix) for ix in range(len(view.x_values)))
            + " |" for iy, y in enumerate(view.y_values)]
    return "\n".join([head, rule, *body])


class StudiesTab:
    """Launch, follow, stop and reopen studies of the live run."""

    def __init__(self, gui: viser.GuiApi, container: viser.GuiTabHandle, runtime: Runtime, refuse: Refuse,
                 report: Report, *, root: str | Path | None = None, sharing: Sharing | None = None) -> None:
        self._gui, self._runtime, self._refuse, self._report, self._root = gui, runtime, refuse, report, root
        self._sharing = sharing
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._drawn_at = 0.0
        self._busy = False
        self._cells: list[viser.GuiButtonGroupHandle] = []
        self.spec: StudySpec | None = None
        self.rows: dict[int, dict[str, Any]] = {}
        self._counts = {p.name: int(p.default) for p in (DRAWS, BUDGET)}
        """The draws and the tuning budget in use: the last ones typed that were accepted."""
        with container:
            with gui.add_folder("New study"):
                self.param1 = gui.add_dropdown("Parameter 1", (NONE,))
                self.range1 = gui.add_text("Range 1", "", hint="START:STOP:COUNT, log:START:STOP:COUNT or V1,V2,...; "
                                                               "tuning: LOW:HIGH")
                self.param2 = gui.add_dropdown("Parameter 2", (NONE,))
                self.range2 = gui.add_text("Range 2", "")
                self.draws = gui.add_text("Monte-Carlo draws", f"{DRAWS.default}", hint=DRAWS.description)
                self.budget = gui.add_text("Tuning budget (runs)", f"{BUDGET.default}", hint=BUDGET.description)
                self.objective = gui.add_text("Objective", "", hint="metric to rank by (tuning: to minimise); "
                                                                    "empty: the run's first")
                self.constraints = gui.add_text("Constraints", "", hint="METRIC OP NUMBER; ... e.g. tau_exceed_s == 0")
                self.scheduler = gui.add_text("Scheduler", "", hint="tcp://HOST:8786; empty: a local cluster")
                self.launch = gui.add_button_group("Launch", (*KIND_OF, "Stop"))
            with gui.add_folder("Results"):
                self.progress = gui.add_progress_bar(0.0)
                self.status = gui.add_markdown("No study yet.")
                self.table = gui.add_markdown("")
                self.image = gui.add_image(np.full((8, 8, 3), 255, dtype=np.uint8), label="Study figure")
                self.cells_folder = gui.add_folder("Load a cell into the live run")
            with gui.add_folder("Stored studies"):
                self.stored = gui.add_dropdown("Study", (NONE,))
                self.stored_actions = gui.add_button_group("Stored", ("Open", "Refresh", "Delete"))
        self.launch.on_click(lambda event: self._guarded(self._launch, event.target.value, event.client))
        self.stored_actions.on_click(lambda event: self._guarded(self._stored_action, event.target.value,
                                                                 event.client))
        self.refresh_list()

    # ----------------------------------------------------------------- wiring

    def rebuild(self) -> None:
        """A new live run: offer its numeric parameters."""
        sim = self._runtime.sim
        if sim is None:
            return
        names = tuple(n for n, p in sim.params.declarations.items() if p.kind in ("float", "int"))
        self.param1.options = names or (NONE,)
        self.param2.options = (NONE, *names)
        if "tau_m" in names:
            self.param1.value = "tau_m"

    def close(self) -> None:
        """Stop a running study and wait for its thread."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=120)

    def _guarded(self, action: Callable[[str, viser.ClientHandle | None], None], value: str,
                 client: viser.ClientHandle | None) -> None:
        try:
            action(value, client)
        except (StudyError, ParamError, ValueError, OSError) as error:
            self._refuse(str(error), client)

    @property
    def running(self) -> bool:
        """Whether a study is at work (its thread may still be closing the cluster)."""
        return self._busy

    # ----------------------------------------------------------------- launching

    def _launch(self, which: str, client: viser.ClientHandle | None) -> None:
        if which == "Stop":
            self._stop.set()
            return
        if which not in KIND_OF:
            raise StudyError(f"unknown study kind {which!r}; choose one of {', '.join(KIND_OF)}")
        if self.running or (self._thread is not None and self._thread.is_alive()):
            raise StudyError("a study is already running; stop it first")
        spec = validated(self.spec_from_form(KIND_OF[which]))
        self._stop.clear()
        self._busy = True
        self._show(spec, {})
        self._thread = threading.Thread(target=self._work, args=(spec,), name="cdm-study", daemon=True)
        self._thread.start()

    def spec_from_form(self, kind: str) -> StudySpec:
        """The study the form describes, based on the live run (its robot, experiment, controller, changes)."""
        rt = self._runtime
        with rt.lock:
            assert rt.spec is not None
            run, base = rt.spec, {**rt.spec.variant, **rt.changed_params()}
            calibration = rt.calibrations.get(run.robot, "none")
        name = f"{run.robot}-{kind}-{dt.datetime.now(dt.UTC):%Y%m%d-%H%M%S}"
        chosen = [(p, r.strip()) for p, r in ((self.param1.value, self.range1.value),
                                              (self.param2.value, self.range2.value)) if p != NONE]
        axes: tuple[Axis, ...] = ()
        tuning = None
        if kind == "grid":
            axes = tuple(Axis(p, tuple(axis_values(r, f"Range of {p}"))) for p, r in chosen)
        if kind == "tune":
            budget = self._count(self.budget, BUDGET)
            tuning = Tuning(dict(parse_gain(f"{p}={r}") for p, r in chosen), budget)
        varied = {a.name for a in axes} | set(tuning.gains if tuning else ())
        constraints = tuple(Constraint.parse(c) for c in self.constraints.value.split(";") if c.strip())
        return StudySpec(name, kind, run.robot, run.experiment, run.controller, calibration,
                         {k: v for k, v in base.items() if k not in varied}, axes,
                         draws=self._count(self.draws, DRAWS) if kind == "mc" else 0, tuning=tuning,
                         constraints=constraints,
                         objective=self.objective.value.strip())

    def _count(self, box: viser.GuiTextHandle, param: Param) -> int:
        """The count typed in `box`, parsed here; garbage is refused quoting it and the last count stays."""
        self._counts[param.name] = count = int(typed_number(box, param, self._counts[param.name]))
        return count

    def _work(self, spec: StudySpec) -> None:
        from cdm_console.studies.cluster import dask_client
        from cdm_console.studies.engine import StudyInterrupted, run_study

        workers = max(1, (os.cpu_count() or 2) - 1)  # leave a core to the live run
        try:
            with dask_client(self.scheduler.value.strip() or None, workers, warm=spec) as client:
                run_study(spec, client, root=self._root, stop=self._stop, on_row=self._arrived)
            self._report(f"Study {spec.name} finished: {len(self.rows)} runs")
        except StudyInterrupted:
            self._report(f"Study {spec.name} stopped: {len(self.rows)} rows kept")
        except Exception as error:  # the tab must survive any failure of a study, and say why
            self._report(f"**⚠ Study {spec.name} failed:** {' '.join(str(error).split())}")
        self.refresh_list()
        self._busy = False
        self._redraw(force=True)

    def _arrived(self, row: dict[str, Any], done: int, total: int) -> None:
        with self._lock:
            self.rows[row["run"]] = row
        self._redraw(force=done == total)

    # ----------------------------------------------------------------- showing

    def _show(self, spec: StudySpec, rows: dict[int, dict[str, Any]]) -> None:
        """Make `spec` the study shown, with its load-a-cell buttons."""
        with self._lock:
            self.spec, self.rows = spec, dict(rows)
        for handle in self._cells:
            handle.remove()
        self._cells = []
        if spec.kind == "grid" and len(spec.axes) <= 2:
            x = spec.axes[0]
            ys = spec.axes[1].values if len(spec.axes) == 2 else (None,)
            with self.cells_folder:
                for y in reversed(ys):
                    label = x.name if y is None else f"{spec.axes[1].name} = {y:g}"
                    group = self._gui.add_button_group(label, tuple(f"{v:g}" for v in x.values))
                    group.on_click(lambda event, y=y: self._guarded(
                        lambda value, client: self.load_cell(float(value), y, client), event.target.value,
                        event.client))
                    self._cells.append(group)
        if spec.kind == "tune":
            with self.cells_folder:
                group = self._gui.add_button_group("Tuning", ("Load the best point",))
                group.on_click(lambda event: self._guarded(lambda _, client: self.load_best(client),
                                                           event.target.value, event.client))
                self._cells.append(group)
        self._redraw(force=True)

    def _redraw(self, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self._drawn_at < REDRAW_S:
            return
        self._drawn_at = now
        with self._lock:
            spec, rows = self.spec, [self.rows[k] for k in sorted(self.rows)]
        if spec is None:
            return
        total = self._total(spec)
        failed = sum(r["status"] != "ok" for r in rows)
        self.progress.value = 100.0 * len(rows) / max(total, 1)
        self.status.content = (f"**{spec.name}** ({spec.kind}): {len(rows)} of {total} runs, {failed} failed"
                               + ("" if not self.running else " — running"))
        objective = objective_of(spec, rows)
        if spec.kind == "grid" and len(spec.axes) <= 2:
            self.table.content = cell_table(grid_view(spec, rows, objective), objective)
        if spec.kind == "tune":
            self.table.content = "  \n".join(summarise(spec, rows).lines(spec)[1:])  # markdown line breaks
        if rows and (spec.kind != "mc" or any(r["status"] == "ok" for r in rows)):
            self.image.image = render(figures(spec, rows, objective)[0])

    @staticmethod
    def _total(spec: StudySpec) -> int:
        if spec.kind == "grid":
            return int(np.prod([len(a.values) for a in spec.axes]))
        return spec.draws + 1 if spec.kind == "mc" else (spec.tuning.budget if spec.tuning else 0)

    def load_cell(self, x: float, y: Any, client: viser.ClientHandle | None = None) -> None:
        """Put a cell's parameter values into the live run (as changes asked for by `client`'s operator)."""
        spec = self.spec
        assert spec is not None and spec.kind == "grid"
        self._load({spec.axes[0].name: x, **({} if y is None else {spec.axes[1].name: y})}, client)

    def load_best(self, client: viser.ClientHandle | None = None) -> None:
        """Put the tuning's best point so far (stable, within constraints) into the live run."""
        spec = self.spec
        assert spec is not None and spec.kind == "tune"
        with self._lock:
            rows = [self.rows[k] for k in sorted(self.rows)]
        best = summarise(spec, rows).best
        if best is None:
            raise StudyError("no run of this tuning is stable and within its constraints yet")
        self._load({name: best[f"param.{name}"] for name in varied_names(spec)}, client)

    def _load(self, values: dict[str, Any], client: viser.ClientHandle | None) -> None:
        spec = self.spec
        assert spec is not None
        if spec.robot != (self._runtime.spec.robot if self._runtime.spec else None):
            raise StudyError(f"this study is of {spec.robot}; switch the live run to it first")
        actor = None if self._sharing is None else self._sharing.actor_of(client)
        for name, value in values.items():
            self._runtime.set_param(name, value, by=None if actor is None else actor.as_dict())
        self._report("Loaded into the live run: " + ", ".join(f"{k} = {v:g}" for k, v in values.items()))

    # ----------------------------------------------------------------- stored studies

    def refresh_list(self) -> None:
        """Re-read the stored studies."""
        names = tuple(store.study_names(self._root))
        self.stored.options = names or (NONE,)

    def _stored_action(self, action: str, client: viser.ClientHandle | None) -> None:
        name = self.stored.value
        if action == "Refresh" or name == NONE:
            self.refresh_list()
            return
        if action == "Delete":
            if self.running and self.spec is not None and self.spec.name == name:
                raise StudyError(f"study {name!r} is running; stop it first")
            store.remove_study(name, self._root)
            self.refresh_list()
            return
        spec = validated(store.load_spec(name, self._root))
        self._show(spec, {r["run"]: r for r in store.load_rows(name, self._root)})
