"""Declared parameters of a Zylon-arm run: gains (per joint), experiment, plant truth and integration.

Defaults come from robot.yaml. In the default mode the user tunes K_p3 and K_p4 and K_p1, K_p2
follow (46); with `expert_gains` on, the kp1_i and kp2_i values are used as given. Their
defaults are the (46) values for the default K_p3, so switching expert mode on changes nothing.
"""

from __future__ import annotations

from cdm_console.control.zylon.gains import gains_46
from cdm_console.model.zylon.cable import CablePairs
from cdm_console.model.zylon.description import MAX_RUN_S, ZylonDescription, run_length_s
from cdm_console.params import Param, Relation, file_param

#: Control tick (s): reference, N_x, Lyapunov monitor and recording; the law acts continuously.
TICK_S = 0.01
RUN_LENGTH = Relation(("hold_s", "step_interval_s", "last_interval_s", "steps"),
                      lambda hold, step, last, steps: run_length_s(hold, step, last, steps) <= MAX_RUN_S,
                      f"hold_s + (steps - 2) step_interval_s + 2 last_interval_s <= {MAX_RUN_S:g} s")
"""The run's length is bounded: the recording keeps one row per tick."""


def gain_params(desc: ZylonDescription) -> list[Param]:
    """K_p3, K_p4 per joint, the expert switch, and K_p1, K_p2 per joint for expert mode."""
    n = desc.arm.n
    nominal = gains_46(CablePairs.build(desc.arm, [desc.cable] * n), desc.kp3_default, desc.kp4_default)
    params = []
    for i in range(n):
        j = i + 1
        params.append(file_param(f"controller.kp3.value[{i}]", f"kp3_{j}", float(desc.kp3_default[i]),
                                 "m/(s·rad)", 0.001, 20.0, 0.01,
                                 f"K_p3 of joint {j}: position gain (anchor velocity per rad of error)", group="gains"))
        params.append(file_param(f"controller.kp4.value[{i}]", f"kp4_{j}", float(desc.kp4_default[i]),
                                 "m/rad", 0.001, 20.0, 0.01,
                                 f"K_p4 of joint {j}: velocity gain (anchor velocity per rad/s)", group="gains"))
    params.append(Param("expert_gains", False, description="Set K_p1, K_p2 freely instead of by (46)",
                        group="gains (expert)"))
    for i in range(n):
        j = i + 1
        params.append(Param(f"kp1_{j}", float(nominal.kp1[i]), "m/s", -200.0, 200.0, 0.01,
                            f"K_p1 of joint {j} (expert mode only; (46) sets it otherwise)", group="gains (expert)"))
        params.append(Param(f"kp2_{j}", float(nominal.kp2[i]), "m/s", -10.0, 10.0, 0.001,
                            f"K_p2 of joint {j} (expert mode only; (46) sets it otherwise)", group="gains (expert)"))
    return params


def experiment_params(desc: ZylonDescription) -> list[Param]:
    """The random-step reference of Section 2.6.2 and the metrics' bands."""
    return [
        Param("seed", 1, "", 0, 2**31 - 1, 1, "Seed of the initial configuration and the steps", group="experiment",
              integer=True),
        file_param("experiment.hold", "hold_s", desc.hold_s, "s", 0.1, 600.0, 1.0, "Hold of the initial configuration",
                   group="experiment",
              relations=(RUN_LENGTH,)),
        file_param("experiment.step_interval", "step_interval_s", desc.step_interval_s, "s", 0.1, 600.0, 1.0,
                   "Length of the first step intervals",
              group="experiment"),
        file_param("experiment.last_interval", "last_interval_s", desc.last_interval_s, "s", 0.1, 600.0, 1.0,
                   "Length of the last two intervals",
              group="experiment"),
        file_param("experiment.steps", "steps", desc.steps, "", 2, 50, 1, "Number of random steps", group="experiment",
                   integer=True),
        file_param("experiment.step_amplitude", "step_amplitude", desc.step_amplitude_rad, "rad", 0.0, 0.5, 0.01,
                   "Steps are drawn in [-A, A]",
              group="experiment"),
        Param("settling_fraction", 0.02, "", 0.001, 0.5, 0.001,
              "Settling band: this fraction of each joint's step, around its target q*",
              group="metrics"),
        Param("settling_floor", 1e-4, "rad", 0.0, 0.1, 1e-5, "Smallest settling band", group="metrics"),
        Param("v_tolerance", 1e-9, "", 0.0, 1.0, 1e-9,
              "Largest increase of V between ticks, relative to V at the step, before an alarm", group="metrics"),
    ]


def plant_params() -> list[Param]:
    """Plant truth (cable draw within Table 1's uncertainty), integration and the drag spring."""
    return [
        Param("cable_draw", False, description="Draw the true cables' parameters within Table 1's uncertainty",
              group="plant truth"),
        Param("cable_seed", 1, "", 0, 2**31 - 1, 1, "Seed of the cable draw", group="plant truth", integer=True),
        Param("plant_substeps", 10, "", 1, 200, 1, f"Plant steps per {TICK_S * 1e3:g} ms tick", group="integration",
              integer=True),
        Param("drag_stiffness", 200.0, "N/m", 0.0, 5000.0, 10.0, "Stiffness of the drag spring at the tip",
              group="interaction"),
    ]


def sensor_params(desc: ZylonDescription) -> list[Param]:
    """How the law reads the plant: the paper's exact continuous full state, or sampled readings."""
    return [
        Param("sensing", "continuous", choices=("continuous", "sampled"), group="sensors", live=False,
              description="continuous: the law reads the exact state in continuous time (the paper's assumption); "
                          "sampled: quantised readings every plant step, command held over the step"),
        Param("joint_encoder_bits", desc.joint_encoder_bits, "bit", 8, 32, 1,
              "Joint encoder resolution (sampled sensing)", group="sensors", integer=True, live=False),
        Param("tension_resolution_n", desc.tension_resolution_n, "N", 1e-4, 10.0, 0.01,
              "Tension reading resolution; strains = tension / K_1 (sampled sensing)", group="sensors", live=False),
    ]


def declared_params(desc: ZylonDescription) -> list[Param]:
    """Every parameter of a random-steps run with the full-state controller."""
    return [*gain_params(desc), *experiment_params(desc), *plant_params(), *sensor_params(desc)]
