"""The computed-torque plug-in appears beside the shipped controllers and runs Exp 1 and Exp 4 headless."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from cdm_console.api import ParamSet, check_plugins, get_kit


def _cli(*args: str) -> str:
    done = subprocess.run([sys.executable, "-m", "cdm_console.cli", *args], capture_output=True, text=True,
                          check=True, timeout=120)
    return done.stdout


def test_it_is_listed_with_its_gains_and_no_plugin_problem() -> None:
    assert "computed_torque" in get_kit("lims_elbow").controllers
    assert not [p for p in check_plugins() if "computed_torque" in p]
    declared = {p["name"]: p for p in json.loads(_cli("params", "--controller", "computed_torque", "--json"))}
    assert declared["wn"]["unit"] == "rad/s" and declared["wn"]["default"] == 85.0
    assert {"zeta", "kbar", "K1", "tau_m", "load_kg"} <= declared.keys()


def test_the_gains_are_the_nominal_error_dynamics_and_change_live() -> None:
    """Kp = wn², Kd = 2 zeta wn; a live change of wn reaches the controller at the next tick."""
    kit = get_kit("lims_elbow")
    sim = kit.build("exp1", "computed_torque")
    ctrl = sim.controller
    params = ParamSet.of(kit.declared_params("exp1", "computed_torque"))
    assert ctrl.kp == pytest.approx(params["wn"] ** 2) and ctrl.kd == pytest.approx(2 * params["zeta"] * params["wn"])
    sim.set_param("wn", 50.0)
    sim.step()
    assert ctrl.kp == pytest.approx(2500.0)


@pytest.mark.parametrize(("experiment", "overrides", "mae_below"), [("exp1", "load_kg=0.7", 0.2),
                                                                     ("exp4", "tau_m=5", None)])
def test_headless_runs_track_and_respect_tau_m(experiment: str, overrides: str, mae_below: float | None) -> None:
    result = json.loads(_cli("run", "--experiment", experiment, "--controller", "computed_torque",
                             "--set", overrides, "--json"))
    metrics = result["metrics"]
    assert result["controller"] == "computed_torque" and "health" not in result
    if mae_below is not None:
        assert metrics["mae_deg"] < mae_below  # 0.11 deg measured; the nominal model misses the 0.7 kg load
    tau_m = result["params"]["tau_m"]
    assert -tau_m <= metrics["tau_hat_min_nm"] and metrics["tau_hat_max_nm"] <= tau_m
    assert metrics["tau_exceed_s"] == 0.0
