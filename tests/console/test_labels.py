"""Every parameter the console can show has a human label; ranges spanning decades get log sliders."""

from __future__ import annotations

from pathlib import Path

import pytest

import cdm_console
from cdm_console.console.labels import label_of
from cdm_console.console.param_widgets import from_widget, is_logarithmic, param_hint, param_label, to_widget
from cdm_console.console.settings import CONSOLE_PARAMS
from cdm_console.params import Param
from cdm_console.registry import get_kit, robot_names


def every_declared_param() -> dict[str, Param]:
    """Each parameter of every robot's (plug-ins included) every experiment × controller, and the console's own."""
    found = {p.name: p for p in CONSOLE_PARAMS}
    for robot in robot_names():
        kit = get_kit(robot)
        for experiment in kit.experiments:
            for controller in kit.controllers:
                try:
                    declared = kit.declared_params(experiment, controller)
                except Exception:  # a pairing the kit does not offer
                    continue
                found.update({p.name: p for p in declared})
    return found


def declared_in_this_package(name: str) -> bool:
    """Whether the parameter is declared by cdm_console itself (a plug-in's is labelled from its description)."""
    package = Path(cdm_console.__file__).parent
    return any(f'"{name}"' in path.read_text(encoding="utf-8") for path in package.rglob("*.py")) or any(
        f"{name}:" in path.read_text(encoding="utf-8") for path in (package.parent / "robots").rglob("*.yaml"))


def test_no_label_is_a_raw_code_name() -> None:
    params = every_declared_param()
    missing = sorted(name for name in params if label_of(name) is None and declared_in_this_package(name))
    assert not missing, f"no human label for {missing}"
    for name, p in params.items():
        label = param_label(p)
        assert label.split(" [")[0] != name, label  # more than the code name with its unit
        assert f"Code name {name} " in param_hint(p)  # the code name stays in the tooltip


def test_labels_carry_symbol_and_unit() -> None:
    params = every_declared_param()
    assert param_label(params["tau_m"]) == "τ_m — joint-torque bound [N·m]"
    assert param_label(params["Kpi_3"]) == "K_π,3 — inverse adaptation rate of π₃ [log₁₀]"


def test_decade_spanning_ranges_get_log_sliders() -> None:
    params = every_declared_param()
    assert is_logarithmic(params["Kpi_1"]) and is_logarithmic(params["L"]) and is_logarithmic(params["eps2"])
    assert not is_logarithmic(params["tau_m"]) and not is_logarithmic(params["motor_encoder_counts"])  # from 0
    kpi = params["Kpi_1"]
    assert to_widget(kpi, 1e6) == 6.0 and from_widget(kpi, 6.0) == 1e6
    assert from_widget(kpi, to_widget(kpi, 2.5e-3)) == pytest.approx(2.5e-3, rel=1e-3)
