"""The Run tab: robot, experiment and controller choice; start/pause, step, reset; speed."""

from __future__ import annotations

from collections.abc import Callable

import viser

from cdm_console.console.guard import guarded
from cdm_console.console.param_widgets import ParamWidgets, Refused
from cdm_console.console.runtime import Runtime
from cdm_console.console.settings import speed_factor
from cdm_console.params import ParamError, ParamSet
from cdm_console.registry import RobotKit

Reporter = Callable[[str], None]


class RunPanel:
    """Run controls; switching robot, experiment or controller rebuilds the run without a restart."""

    def __init__(self, gui: viser.GuiApi, runtime: Runtime, robots: list[str], settings: ParamSet,
                 on_refused: Refused, report: Reporter, *, apply_interval_s: float) -> None:
        self._runtime = runtime
        self._report = report
        spec = runtime.spec
        kit = runtime.kit
        assert spec is not None and kit is not None
        self.robot = gui.add_dropdown("Robot", robots, initial_value=spec.robot)
        self.experiment = gui.add_dropdown("Experiment", kit.experiments, initial_value=spec.experiment)
        self.controller = gui.add_dropdown("Controller", kit.controllers, initial_value=spec.controller)
        buttons = gui.add_button_group("Run", ("Pause", "Start", "Step", "Reset"))
        self.buttons = buttons
        run_params = [p for p in settings.declarations.values() if p.group == "run"]
        self.settings = ParamWidgets(gui, run_params, settings.values, self._set_setting,
                                     on_refused, apply_interval_s=apply_interval_s, group_folders=False)
        self._settings = settings
        self._refreshing = False
        self.loop = gui.add_checkbox("Loop at end", runtime.loop_at_end,
                                     hint="Start the run over when it reaches its duration")
        self.show_links = gui.add_checkbox("Show links", True, hint="Hide the links to see the cables behind them")
        self.robot.on_update(guarded(lambda _: self._switch(robot=self.robot.value), on_refused,
                                     what="Switching the robot"))
        self.experiment.on_update(guarded(lambda _: self._switch(experiment=self.experiment.value), on_refused,
                                          what="Switching the experiment"))
        self.controller.on_update(guarded(lambda _: self._switch(controller=self.controller.value), on_refused,
                                          what="Switching the controller"))
        buttons.on_click(guarded(lambda event: self.press(event.target.value), on_refused, what="That run button"))
        self.loop.on_update(guarded(lambda _: setattr(runtime, "loop_at_end", bool(self.loop.value)), on_refused,
                                    what="Loop at end"))

    def press(self, button: str) -> None:
        """Act on one of the run buttons."""
        actions = {"Pause": self._runtime.pause, "Start": self._runtime.resume,
                   "Step": self._runtime.step_once, "Reset": self._runtime.reset}
        if button not in actions:
            raise ParamError(f"unknown run button {button!r}; the buttons are {', '.join(actions)}")
        actions[button]()

    def _set_setting(self, name: str, value: object, _client: viser.ClientHandle | None = None) -> object:
        stored = self._settings.set(name, value)
        if name == "speed":
            self._runtime.set_speed(speed_factor(stored))
        return stored

    def _switch(self, **choice: str) -> None:
        spec = self._runtime.spec
        assert spec is not None
        if self._refreshing or all(getattr(spec, key) == value for key, value in choice.items()):
            return  # the dropdown is showing what already runs (a refresh, not the operator)
        try:
            self._runtime.switch(**choice)
        except Exception as error:  # a kit that cannot build this run must not take the console down
            self._report(f"**⚠ Could not switch:** {type(error).__name__}: {error}")
            self.refresh_choices(self._runtime.kit)
            return
        self._report("")

    def refresh_choices(self, kit: RobotKit | None) -> None:
        """Show the running robot/experiment/controller and that robot's options."""
        spec = self._runtime.spec
        if spec is None or kit is None:
            return
        self._refreshing = True
        try:
            self.experiment.options = kit.experiments
            self.controller.options = kit.controllers
            self.robot.value = spec.robot
            self.experiment.value = spec.experiment
            self.controller.value = spec.controller
        finally:
            self._refreshing = False
