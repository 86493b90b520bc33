"""Which robots the console knows (shipped and plug-in), and how to build a run of each.

A robot kit is the one entry point the CLI and the console use for a robot: it lists the
robot's controllers and experiments, declares their parameters and builds a `Simulation`.
Shipped kits are imported lazily so that `cdm-console run --robot X` loads only robot X; plug-in
kits and controllers come from entry points (see `cdm_console.plugins`).
"""

from __future__ import annotations

import importlib
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING, Any, Protocol

from cdm_console import plugins
from cdm_console.params import Param
from cdm_console.plugins import ControllerPlugin
from cdm_console.resources import ROBOTS_DIR

if TYPE_CHECKING:  # numpy and the simulation types load with a kit, not with the command line
    from cdm_console.sim.simulation import Simulation

__all__ = ["ROBOTS_DIR", "RobotKit", "check_plugins", "controller_plugins", "get_kit", "robot_choices",
           "robot_names"]


class RobotKit(Protocol):
    """What every robot provides to the CLI and console."""

    name: str
    title: str
    controllers: tuple[str, ...]
    experiments: tuple[str, ...]
    default_controller: str
    default_experiment: str

    def declared_params(self, experiment: str, controller: str) -> list[Param]:
        """Every parameter a run of (experiment, controller) accepts, with defaults from robot.yaml."""

    def build(
        self,
        experiment: str,
        controller: str,
        *,
        overrides: dict[str, Any] | None = None,
        calibration: str = "none",
    ) -> Simulation:
        """A ready-to-step simulation; `overrides` are validated against `declared_params`."""

    def variants(self, experiment: str) -> list[dict[str, Any]]:
        """Parameter sets the paper runs for this experiment (e.g. the three loads of Exp 1)."""

    def paper_values(self, experiment: str, controller: str, variant: dict[str, Any]) -> dict[str, Any]:
        """The paper's reported metrics for this run, where it reports them (else empty)."""


@dataclass(frozen=True)
class KitEntry:
    """Where a robot kit lives: module path and attribute of the kit object."""

    module: str
    attribute: str = "KIT"


KITS: dict[str, KitEntry] = {
    "lims_elbow": KitEntry("cdm_console.kits.lims_elbow"),
    "zylon_6dof": KitEntry("cdm_console.kits.zylon_6dof"),
    "cdsm_3dof": KitEntry("cdm_console.kits.cdsm_3dof"),
}


@cache
def _plugin_kits() -> dict[str, RobotKit]:
    return plugins.discover_kits(KITS)


@cache
def _plugin_controllers() -> dict[str, dict[str, ControllerPlugin]]:
    return plugins.discover_controllers()


def robot_names() -> list[str]:
    """Names of every robot: the shipped ones, then the plug-ins' that load and pass their checks."""
    return [*sorted(KITS), *sorted(_plugin_kits())]


def robot_choices() -> list[str]:
    """The shipped robots, then every plug-in robot's declared name, without importing any plug-in.

    For command-line choices, so that `--help` stays cheap; a plug-in that turns out broken is
    refused by `get_kit` in one line.
    """
    return [*sorted(KITS), *(name for name in plugins.declared_kit_names() if name not in KITS)]


def get_kit(name: str) -> RobotKit:
    """The kit for robot `name`, or a ValueError listing the known robots."""
    if name not in KITS and name in plugins.declared_kit_names():
        found = _plugin_kits().get(name)
        if found is None:
            raise ValueError(f"robot {name!r} is a broken plug-in: {plugins.problem_of(name)}")
        return found
    try:
        entry = KITS[name]
    except KeyError:
        raise ValueError(f"unknown robot {name!r}; available: {', '.join(robot_names())}") from None
    return getattr(importlib.import_module(entry.module), entry.attribute)


def controller_plugins(robot: str, builtin: Iterable[str]) -> dict[str, ControllerPlugin]:
    """Plug-in controllers for `robot`; one whose name is a built-in controller is reported and left out."""
    builtin = set(builtin)
    accepted = {}
    for name, plugin in _plugin_controllers().get(robot, {}).items():
        if name in builtin:
            plugins.report(f"plug-in {name!r} (cdm_console.controllers): {robot} already has a controller "
                           f"{name!r}; skipped")
        else:
            accepted[name] = plugin
    return accepted


def check_plugins(robot: str | None = None) -> list[str]:
    """Load the plug-ins now and return every problem found, one line each: of every plug-in (also for robots
    that take none), or with `robot` of those a run of that robot loads (its kit, its plug-in controllers)."""
    if robot is not None:
        kit = get_kit(robot)
        if hasattr(kit, "plugin_controllers"):
            _ = kit.plugin_controllers
        return plugins.problems()
    names = robot_names()
    for robot, by_name in _plugin_controllers().items():
        if robot not in names:
            for name in by_name:
                plugins.report(f"plug-in {name!r} (cdm_console.controllers): unknown robot {robot!r}; "
                               f"available: {', '.join(names)}")
            continue
        kit = get_kit(robot)
        if not hasattr(kit, "plugin_controllers"):
            for name in by_name:
                plugins.report(f"plug-in {name!r} (cdm_console.controllers): robot {robot} takes no plug-in "
                               "controllers")
            continue
        _ = kit.plugin_controllers
    return plugins.problems()
