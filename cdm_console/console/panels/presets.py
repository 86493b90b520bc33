"""The Presets tab: one button per paper experiment variant, and the last run's metrics beside the paper's."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import viser

from cdm_console.claims.cli import kit_claims
from cdm_console.claims.evaluate import ClaimResult, judge_known, run_of
from cdm_console.claims.expression import RunRef
from cdm_console.claims.ledger import Claim
from cdm_console.console.folders import filled_folder
from cdm_console.console.guard import Refused, guarded
from cdm_console.console.labels import label_of
from cdm_console.console.results import RunResult
from cdm_console.console.runtime import Runtime
from cdm_console.registry import RobotKit

Reporter = Callable[[str], None]


def variant_text(variant: dict[str, Any], *, names: Callable[[str], str] = lambda name: name) -> str:
    """'load_kg = 0.7' for a variant (each name through `names`); 'paper setting' when it has no values of its own."""
    return ", ".join(f"{names(k)} = {v:g}" if isinstance(v, float) else f"{names(k)} = {v}"
                     for k, v in variant.items()) or "paper setting"


def shown_name(name: str) -> str:
    """What the page calls a parameter: the symbol of its label ('τ_m'), else the label, else the code name."""
    label = label_of(name)
    return name if label is None else label.split(" — ", 1)[0]


def experiment_title(kit: RobotKit, experiment: str) -> str:
    """The experiment's title from kits that describe their experiments (`kit.experiment(name)['title']`).

    Not part of the `RobotKit` protocol (the LIMS and Zylon kits offer it); otherwise the name.
    """
    describe = getattr(kit, "experiment", None)
    title = describe(experiment).get("title") if callable(describe) else None
    return str(title or experiment)


def _number(value: Any) -> str:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    return f"{value:.4g}"


def result_markdown(result: RunResult | None) -> str:
    """The finished run's metrics in a table, the paper's value beside each where it reports one."""
    if result is None:
        return "_No run has finished yet. Pick a preset, or let the current run reach its end._"
    lines = [f"**{result.experiment} · {result.controller}** ({variant_text(result.variant, names=shown_name)})", "",
             "| metric | this run | paper |", "|---|---|---|"]
    for name, value in result.metrics.items():
        if isinstance(value, (dict, list, tuple)):
            continue
        lines.append(f"| {name} | {_number(value)} | {_number(result.paper[name]) if name in result.paper else '—'} |")
    for name in result.paper.keys() - result.metrics.keys():
        lines.append(f"| {name} | — | {_number(result.paper[name])} |")
    if result.changed:
        changes = ", ".join(f"{name} = {_number(value)}" for name, value in result.changed.items())
        lines += ["", f"_Changed from the experiment's setting: {changes} — not the paper's condition._"]
    if not result.paper:
        lines += ["", "_The paper reports no number for this run._"]
    return "\n".join(lines)


def claims_markdown(claims: tuple[Claim, ...], known: dict[RunRef, dict[str, Any]], ran: RunRef) -> str:
    """The paper's claims on the run that just ended: holds / fails where every run they need has ended."""
    mine = [c for c in claims if ran in c.runs]
    if not mine:
        return "_No claim of the paper is about this run._"
    lines = ["**Claims about this run**", ""]
    for claim in mine:
        verdict = judge_known(claim, known)
        if isinstance(verdict, ClaimResult):
            mark = "✅ holds" if verdict.holds else "❌ fails"
            numbers = ", ".join(f"{label} = {_number(v)}" for label, v in verdict.numbers.items())
            paper = "" if claim.paper is None else f"; paper {_number(claim.paper)}"
            lines.append(f"- {mark} — {claim.claim} ({claim.where}): {numbers}{paper}")
            if not verdict.holds and claim.why:
                lines.append(f"  - why: {claim.why}")
        else:
            need = ", ".join(run.label() for run in verdict)
            lines.append(f"- … {claim.claim} ({claim.where}): needs {need}")
    return "\n".join(lines)


class PresetsPanel:
    """Buttons that load and start one of the paper's runs; the result table below them."""

    def __init__(self, gui: viser.GuiApi, container: viser.GuiTabHandle, runtime: Runtime, report: Reporter,
                 refuse: Refused) -> None:
        self._gui = gui
        self._container = container
        self._runtime = runtime
        self._report = report
        self._refuse = refuse
        self._buttons: list[viser.GuiButtonHandle] = []
        self._handles: list[viser.GuiMarkdownHandle | viser.GuiButtonHandle] = []
        self._shown: RunResult | None = None
        self._robot: str | None = None
        """The robot whose buttons are shown."""
        self._claims: tuple[Claim, ...] = ()
        self._known: dict[RunRef, dict[str, Any]] = {}
        """Metrics of the paper's runs that ended in this console, for the claims that compare runs."""
        with container:
            gui.add_markdown("One click runs the paper's experiment live with the chosen controller; "
                             "its metrics appear below when it ends.")
            self._folder = gui.add_folder("Experiments")
            """Stays empty: `rebuild` puts a filled one in its place."""
            self.results = gui.add_markdown(result_markdown(None))
            self.claims = gui.add_markdown("")

    def rebuild(self) -> None:
        """A heading per experiment (its title where the kit gives one), a button per paper variant.

        Only when the robot changed: the buttons of the robot shown stay where the operator clicks.
        """
        kit = self._runtime.kit
        assert kit is not None
        if kit.name == self._robot:
            return
        self._robot = kit.name
        self._handles.clear()
        self._buttons.clear()
        self._claims = kit_claims(kit)
        self._known.clear()
        with self._container, filled_folder(self._gui, "Experiments", replaces=self._folder) as self._folder:
            for experiment in kit.experiments:
                self._handles.append(self._gui.add_markdown(f"**{experiment_title(kit, experiment)}**"))
                for variant in kit.variants(experiment) or [{}]:
                    button = self._gui.add_button(f"{experiment} · {variant_text(variant, names=shown_name)}",
                                                  hint=f"Run {experiment} with {variant_text(variant)}")
                    button.on_click(guarded(lambda _, e=experiment, v=variant: self.run(e, v), refuse=self._refuse,
                                            what=f"Loading {experiment}"))
                    self._buttons.append(button)
                    self._handles.append(button)

    def run(self, experiment: str, variant: dict[str, Any]) -> None:
        """Load the paper's run with the current controller and start it."""
        spec = self._runtime.spec
        assert spec is not None
        try:
            self._runtime.load(spec.robot, experiment, spec.controller, variant=variant)
        except Exception as error:  # e.g. this controller is not offered for that experiment
            self._report(f"**⚠ Could not load {experiment}:** {type(error).__name__}: {error}")
            return
        self._report("")
        self._runtime.resume()

    def refresh(self) -> None:
        """Show the latest finished run's table once."""
        result = self._runtime.result
        if result is not self._shown:
            self.results.content = result_markdown(result)
            self._shown = result
            self.claims.content = self._claims_text(result)

    def _claims_text(self, result: RunResult | None) -> str:
        """Record a paper run that ended under the paper's condition, and show its claims."""
        if result is None or result.changed or "error" in result.metrics:
            return "" if result is None else "_Claims are checked on the paper's conditions only._"
        ran = run_of(result.experiment, result.controller, result.variant)
        self._known[ran] = {**result.metrics, "health": "ok"}
        return claims_markdown(self._claims, self._known, ran)
