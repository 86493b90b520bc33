"""Plug-ins found through package entry points: extra robot kits and extra controllers for a shipped robot.

A package declares, in its own `pyproject.toml`,

    [project.entry-points."cdm_console.kits"]
    my_robot = "my_package.kit:KIT"                  # an object implementing `RobotKit`

    [project.entry-points."cdm_console.controllers"]
    my_controller = "my_package.controller:PLUGIN"    # a `ControllerPlugin`

Discovery never raises: a plug-in that fails to import, fails validation or collides with a name
already taken is left out and reported in one line naming it and the problem (`problems()`), and
everything else starts normally.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from functools import cache
from importlib import metadata
from pathlib import Path
from typing import Any

from cdm_console.params import Param, ParamError, ParamSet

KIT_GROUP = "cdm_console.kits"
CONTROLLER_GROUP = "cdm_console.controllers"

#: Attributes every kit must carry (see `cdm_console.registry.RobotKit`).
KIT_ATTRIBUTES = ("name", "title", "controllers", "experiments", "default_controller", "default_experiment")
KIT_METHODS = ("declared_params", "build", "variants", "paper_values")

_problems: list[str] = []


@dataclass(frozen=True)
class ControllerPlugin:
    """A controller for a shipped robot: how to build it, what it declares, and its preset values."""

    robot: str
    """The robot it drives (e.g. 'lims_elbow')."""
    name: str
    """Its name in menus, `--controller` and sessions; must equal the entry point's name."""
    factory: Callable[..., Any]
    """Builds the controller; the robot's kit says with which arguments (LIMS: knowledge, params, dt)."""
    params: tuple[Param, ...]
    """Its own declared parameters (gains), beside the robot's rig and trajectory parameters."""
    presets: Mapping[str, Any] = field(default_factory=dict)
    """Default values (declared units) for its parameters or the robot's, like a robot file's preset."""
    description: str = ""

    def check(self) -> None:
        """Raise ValueError naming the first thing wrong with the declaration."""
        if not callable(self.factory):
            raise ValueError("factory is not callable")
        if not all(isinstance(p, Param) for p in self.params):
            raise ValueError("params must all be cdm_console.api.Param")
        declared = ParamSet.of(self.params)
        for name, value in self.presets.items():
            if name in declared:
                declared.checked(name, value)


def report(problem: str) -> None:
    """Record one plug-in problem (once)."""
    if problem not in _problems:
        _problems.append(problem)


def problems() -> list[str]:
    """Every problem found so far, one line each."""
    return list(_problems)


def problem_of(name: str) -> str:
    """The reported problem of plug-in `name` (or that there is none)."""
    return next((p for p in _problems if p.startswith(f"plug-in {name!r} ")), "no problem reported")


def declared_kit_names() -> list[str]:
    """Robot names the installed kit plug-ins declare, read from their metadata (nothing imported)."""
    return sorted({entry.name for entry in _entries(KIT_GROUP)})


def _label(entry: metadata.EntryPoint) -> str:
    dist = getattr(entry, "dist", None)
    origin = f" from {dist.name}" if dist is not None else ""
    return f"plug-in {entry.name!r} ({entry.group} = {entry.value}{origin})"


def _load(entry: metadata.EntryPoint) -> Any:
    """The entry point's object, or None after reporting why it could not be loaded."""
    try:
        return entry.load()
    except Exception as exc:  # a plug-in's import may fail in any way; report it, never crash
        report(f"{_label(entry)}: cannot be loaded: {type(exc).__name__}: {exc}")
        return None


@cache
def _entries(group: str) -> tuple[metadata.EntryPoint, ...]:
    """The group's entry points by name; scanned once a process (each scan reads every installed distribution)."""
    return tuple(sorted(metadata.entry_points(group=group), key=lambda e: e.name))


def check_kit(kit: Any, name: str) -> None:
    """Raise ValueError naming the first thing a kit lacks."""
    missing = [a for a in KIT_ATTRIBUTES if not hasattr(kit, a)]
    missing += [m for m in KIT_METHODS if not callable(getattr(kit, m, None))]
    if missing:
        raise ValueError(f"not a robot kit: missing {', '.join(missing)}")
    if kit.name != name:
        raise ValueError(f"kit.name is {kit.name!r}; expected the entry point's name {name!r}")
    if kit.default_controller not in kit.controllers:
        raise ValueError(f"default_controller {kit.default_controller!r} is not one of its controllers")
    if kit.default_experiment not in kit.experiments:
        raise ValueError(f"default_experiment {kit.default_experiment!r} is not one of its experiments")
    urdf = getattr(kit, "urdf_path", None)
    if urdf is None or not Path(urdf).is_file():
        raise ValueError(f"urdf_path {urdf!s} is not a file")
    kit.declared_params(kit.default_experiment, kit.default_controller)


def discover_kits(taken: Iterable[str]) -> dict[str, Any]:
    """Valid plug-in kits by robot name; names in `taken` (the shipped robots) are refused."""
    taken = set(taken)
    found: dict[str, Any] = {}
    for entry in _entries(KIT_GROUP):
        if entry.name in taken or entry.name in found:
            report(f"{_label(entry)}: robot name {entry.name!r} is already taken; skipped")
            continue
        kit = _load(entry)
        if kit is None:
            continue
        try:
            check_kit(kit, entry.name)
        except Exception as exc:  # validation runs the plug-in's own code
            report(f"{_label(entry)}: invalid kit: {exc}")
            continue
        found[entry.name] = kit
    return found


def discover_controllers() -> dict[str, dict[str, ControllerPlugin]]:
    """Plug-in controllers that pass their own checks, by robot then name (the robot's kit checks the rest)."""
    found: dict[str, dict[str, ControllerPlugin]] = {}
    for entry in _entries(CONTROLLER_GROUP):
        plugin = _load(entry)
        if plugin is None:
            continue
        try:
            if not isinstance(plugin, ControllerPlugin):
                raise ValueError(f"expected a cdm_console.api.ControllerPlugin, got {type(plugin).__name__}")
            if plugin.name != entry.name:
                raise ValueError(f"name is {plugin.name!r}; expected the entry point's name {entry.name!r}")
            plugin.check()
        except (ValueError, ParamError) as exc:
            report(f"{_label(entry)}: invalid controller: {exc}")
            continue
        by_name = found.setdefault(plugin.robot, {})
        if plugin.name in by_name:
            report(f"{_label(entry)}: controller name {plugin.name!r} is already taken for {plugin.robot}; skipped")
            continue
        by_name[plugin.name] = plugin
    return found
