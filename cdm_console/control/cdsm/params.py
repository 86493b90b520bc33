"""Declared parameters of a CDSM run: controller gains, tension bounds, the path and the plant.

Defaults of the gains come from the presets in robot.yaml (Tables 3 and 4, and the pole-placement
PID of pid_tuning.py), their only home: a gain missing from its preset is refused. The declarations
give the ranges, units and panel groups the console and the CLI use.
"""

from __future__ import annotations

from typing import Any

from cdm_console.model.cdsm.description import CdsmDescription
from cdm_console.params import Param, ParamError, Relation, file_param, require_choice

CONTROLLERS = ("theorem1", "theorem2", "pid")


def _gain(name: str, preset: dict[str, Any], low: float, high: float, group: str,
          description: str, unit: str = "-", *, live: bool = True) -> Param:
    """A gain whose default is the preset's value: the robot file is its only home, so a missing one is refused."""
    if name not in preset:
        raise ParamError(f"{name}: missing; expected a number in [{low:g}, {high:g}] (a gain's only "
                         "home is its preset)")
    value = preset[name]
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ParamError(f"{name}: expected a number in [{low:g}, {high:g}], got {value!r}")
    default = float(value)
    return Param(name, default, unit, low, high, step=(high - low) / 1000, description=description, group=group,
                 live=live)


def _pid_params(preset: dict[str, Any]) -> list[Param]:
    out = []
    for j in (1, 2, 3):
        out += [
            _gain(f"Kp_{j}", preset, 0, 5000, "PID", f"proportional gain of joint {j}", "N·m/rad"),
            _gain(f"Ki_{j}", preset, 0, 5000, "PID", f"integral gain of joint {j}, N·m/(rad·s)"),
            _gain(f"Kd_{j}", preset, 0, 500, "PID", f"derivative gain of joint {j}", "N·m·s/rad"),
        ]
    out.append(Param("pid_start", "empty", "", description="the integral at t = 0: 'empty' (a PID started with "
                     "the run; the arm sags until it holds g) or 'holding' (preloaded with the nominal g(q(0)), "
                     "as if the PID had held the arm at q(0) before the run)", group="PID",
                     choices=("empty", "holding"), live=False))
    return out


def high_level_params(controller: str, preset: dict[str, Any]) -> list[Param]:
    """Gains of the high-level law of `controller`, defaults from its preset."""
    if controller == "pid":
        return _pid_params(preset)
    out = [_gain("Lambda", preset, 0.01, 50, "high level", "Lambda = value * I3, sliding-surface slope (16), 1/s")]
    out += [_gain(f"KD_{j}", preset, 0, 200, "high level", f"K_D of joint {j} (15), N·m·s/rad") for j in (1, 2, 3)]
    out += [_gain(f"Kpi_{i}", preset, 1e-3, 1e9, "adaptation", f"K_pi entry {i}: inverse rate of pi_{i} (19, 21)")
            for i in range(1, 14)]
    out.append(_gain("pi_hat0_scale", preset, 0.0, 2.0, "adaptation", "pi_hat(0) = scale * pi (Sec. 6.2.2)",
                     live=False))
    if controller == "theorem1":
        return [
            *out,
            _gain("rho", preset, 0, 1000, "robust", "rho, magnitude of the robust term (18)", "N·m"),
            _gain("eps1", preset, 1e-4, 10, "robust", "epsilon_1, boundary layer of |sigma| (52)", "rad/s"),
        ]
    return [
        *out,
        _gain("lambda_s", preset, 1e-3, 100, "robust",
              "lambda, inverse adaptation rate of the bound (22), rad/(N·m)"),
        _gain("beta0", preset, 0, 10, "robust", "beta_0, leakage of pi_hat (21): beta0/K_pi,i in 1/s"),
        _gain("beta", preset, 0, 10, "robust", "beta, leakage of the bound estimate (22), rad/(N·m·s)"),
        _gain("eps2", preset, 1e-5, 10, "robust",
              "epsilon_2 of the robust term (20), N·m·rad/s: layer |sigma| < eps2/vs"),
        _gain("varsigma0", preset, 0, 500, "robust", "initial estimate of the uncertainty bound", "N·m",
              live=False),
        _gain("pi_proj_range", preset, 0.05, 10, "adaptation", "Proj box of (21): pi_hat in pi (1 +- range)",
              live=False),
    ]


def low_level_params(preset: dict[str, Any]) -> list[Param]:
    """Gains of the tension loop (eqs. 54, 59), shared by every controller."""
    return [
        _gain("Lambda1", preset, 0.01, 100, "low level", "Lambda_1 = value * I6 (54), 1/s"),
        _gain("K_s", preset, 0, 1000, "low level", "K_s = value * I6 (59); K_s + 1 in 1/s"),
        _gain("K_r", preset, 0, 1000, "low level", "K_r = value * I6 (59), N/s^2"),
    ]


def run_params(desc: CdsmDescription) -> list[Param]:
    """Tension bounds, path timing, initial error and plant knobs (defaults from robot.yaml)."""
    p, f = desc.path, file_param
    return [
        f("tensions.t_min", "T_min", desc.t_min, "N", 1, 500, 1, "lower tension bound of the distribution",
          "distribution", relations=(Relation(("T_min", "T_max"), lambda low, high: low < high, "T_min < T_max"),)),
        f("tensions.t_max", "T_max", desc.t_max, "N", 100, 5000, 10, "upper tension bound of the distribution",
          "distribution"),
        f("path.arc_duration", "arc_duration", p["arc_duration"], "s", 1, 20, 0.1, "duration of the arc P0P1",
          "trajectory", live=False),
        f("path.line_duration", "line_duration", p["line_duration"], "s", 0.5, 20, 0.1, "duration of the line P1P2",
          "trajectory", live=False),
        f("path.line_length", "line_length", p["line_length"] * 1e3, "mm", 10, 300, 1, "length of the line P1P2",
          "trajectory", live=False),
        f("path.initial_error", "initial_error", p["initial_error"], "rad", 0, 0.3, 0.01,
          "q(0) - q_d(0) on every joint", "trajectory", live=False),
        f("plant_truth.routing_error", "routing_error", desc.routing_error_m * 1e3, "mm", 0, 10, 0.1,
          "std of the plant's attachment-point errors (unknown to the controller)", "plant", live=False),
        f("plant_truth.routing_error_seed", "routing_error_seed", desc.routing_error_seed, "", 0, 2**31 - 1, 1,
          "seed of the plant's attachment-point errors (a Monte-Carlo draw varies it)", "plant", integer=True,
          live=False),
        f("routing.capstan_mu", "capstan_mu", float(desc.routing.mu), "-", 0, 0.5, 0.01,
          "capstan friction coefficient (plant and model)", "plant", live=False),
        Param("capstan_model", "sliding", "", description="the controller's L: 'sliding' uses each cable's measured "
              "direction, 'paid_out' the paper's e^(+mu phi) of eq. (A2) at all times",
              group="plant", choices=("sliding", "paid_out"), live=False),
        f("cables.stiffness", "cable_stiffness", desc.cable_stiffness * 1e-3, "N/mm", 5, 1000, 1,
          "lumped input-side cable stiffness", "plant", live=False),
        f("joints.viscous_friction", "joint_friction", desc.joint_friction, "N·m·s/rad", 0, 10, 0.01,
          "true joint viscous friction F", "plant", live=False),
        f("rates.plant_step", "plant_step", desc.plant_step_s * 1e3, "ms", 0.05, 2, 0.05, "plant integration step",
          "plant", live=False),
    ]


def declared(desc: CdsmDescription, controller: str) -> list[Param]:
    """Every parameter of a charging run with `controller`."""
    require_choice("controller", controller, CONTROLLERS)
    preset = desc.presets[controller]["values"]
    return [*high_level_params(controller, preset), *low_level_params(preset), *run_params(desc)]
