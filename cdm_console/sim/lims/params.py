"""Declared parameters of a LIMS elbow run that belong to the rig, not to a controller.

Groups: the torque bound, the load, the plant's truth (never read by a controller), the rig's
non-idealities (each off by default), the disturbances (scripted hand, stick) and integration.
Where the robot file has the number (plant truth, the rig's sensor values, the tip distance) it
comes from the file: `rig_params(description)` builds the declarations from it. The experiments'
numbers (tau_m, the stick, the hand's sweep) live in the robot file's experiments only: the
defaults here are neutral (loosest bound, an unbreakable stick at 0 deg) and every experiment sets its own.
"""

from __future__ import annotations

from cdm_console.model.lims.description import LimsDescription
from cdm_console.model.robot_file import RobotFileError
from cdm_console.params import Param, ParamError

LIMIT_PARAMS: tuple[Param, ...] = (
    Param("tau_m", 20.0, "N·m", 0.5, 20.0, 0.1,
          "Joint-torque bound tau_m of sigma (eq. 7); monitored for all (each experiment sets the paper's)",
          group="limits"),
)


def load_params(d: LimsDescription) -> tuple[Param, ...]:
    """The point load at the tip (its distance from the robot file)."""
    return (
        Param("load_kg", 0.0, "kg", 0.0, 3.0, 0.05,
              f"Point load at the link end ({d.tip_distance_m * 1e3:g} mm); unknown to controllers", group="load"),
    )


def truth_params(d: LimsDescription) -> tuple[Param, ...]:
    """The plant's truth, defaults from the robot file's `cables.stiffness` and `plant_truth`."""
    truth = d.truth
    rows = (
        ("cables.stiffness", "k_true", d.stiffness_n_per_m * 1e-3, "N/mm", 5.0, 100.0, 0.5,
         "True cable stiffness k of the plant"),
        ("plant_truth.damping", "damping_nms", truth["damping"], "N·m·s/rad", 0.0, 1.0, 0.005,
         "True joint damping B_0"),
        ("plant_truth.true_fkin_scale", "true_fkin_scale", truth["true_fkin_scale"], "", -0.05, 0.05, 0.0005,
         "True f_kin = ideal x (1 + scale)"),
        ("plant_truth.true_fkin_offset", "true_fkin_offset_mm", truth["true_fkin_offset"] * 1e3, "mm", -1.0, 1.0,
         0.01, "Constant offset of the true f_kin (cable length)"),
        ("plant_truth.true_fkin_ripple", "true_fkin_ripple_mm", truth["true_fkin_ripple"] * 1e3, "mm", -0.5, 0.5,
         0.01, "Amplitude of a 3-theta ripple in true f_kin"),
    )
    params = []
    for field, name, value, unit, low, high, step, text in rows:
        try:
            # rounded: the value in its declared unit without binary noise (0.05 mm, not 0.05000000000000001)
            params.append(Param(name, round(value, 12), unit, low, high, step, text, group="plant truth"))
        except ParamError as exc:
            raise RobotFileError(f"{d.path}: {field}: {exc}") from None
    return tuple(params)


def nonideal_params(d: LimsDescription) -> tuple[Param, ...]:
    """The rig's non-idealities, each off by default; the descriptions quote the robot file's rig values."""
    return (
        Param("joint_encoder_bits", 0, "bit", 0, 32, 1,
              f"Joint encoder resolution (0 = ideal; the rig: {d.joint_encoder_bits})",
              group="non-idealities", integer=True),
        Param("motor_encoder_counts", 0, "", 0, 10_000_000, 1000,
              f"Motor encoder counts per drum turn (0 = ideal; the rig: {d.motor_encoder_counts})",
              group="non-idealities", integer=True),
        Param("tension_resolution_n", 0.0, "N", 0.0, 1.0, 0.01,
              f"Tension sensor resolution (0 = ideal; the rig: {d.tension_resolution_n:g})", group="non-idealities"),
        Param("joint_coulomb_nm", 0.0, "N·m", 0.0, 1.0, 0.005, "Coulomb friction at the joint", group="non-idealities"),
        Param("motor_coulomb_nm", 0.0, "N·m", 0.0, 0.5, 0.001, "Coulomb friction at the motor drum",
              group="non-idealities"),
        Param("drive_delay_ms", 0, "ms", 0, 20, 1, "Communication delay PC -> drive (whole control periods)",
              group="non-idealities", integer=True),
    )


DISTURBANCE_PARAMS: tuple[Param, ...] = (
    Param("drag_amplitude_deg", 0.0, "deg", 0.0, 60.0, 1.0,
          "Scripted hand: amplitude of the hand's sweep (0 = no scripted hand)", group="disturbance"),
    Param("drag_period_s", 20.0, "s", 1.0, 60.0, 0.5,
          "Scripted hand: duration of one sweep (up and down; Exp 4 sets its own)", group="disturbance"),
    Param("drag_start_s", 1.0, "s", 0.0, 60.0, 0.5, "Scripted hand: start time", group="disturbance"),
    Param("hand_stiffness", 400.0, "N/m", 10.0, 5000.0, 10.0, "Hand (drag) spring stiffness", group="disturbance"),
    Param("hand_damping", 4.0, "N·s/m", 0.0, 100.0, 0.5, "Hand (drag) damping", group="disturbance"),
    Param("stick_enabled", False, description="Place the stick obstacle", group="disturbance"),
    Param("stick_angle_deg", 0.0, "deg", -80.0, 80.0, 0.1,
          "Joint angle at which the link meets the stick (Exp 5 sets the paper's)", group="disturbance"),
    Param("stick_break_n", 100.0, "N", 0.1, 100.0, 0.1,
          "Force at which the stick breaks (Exp 5 sets the paper's strength)", group="disturbance"),
    Param("stick_stiffness", 2000.0, "N/m", 100.0, 1.0e5, 100.0,
          "Contact stiffness of the stick at the tip (a 30 mm wooden stirrer cantilever: about 2 kN/m)",
          group="disturbance"),
)

INTEGRATION_PARAMS: tuple[Param, ...] = (
    Param("plant_substeps", 1, "", 1, 16, 1, "Plant RK4 steps per drive period (1 = 10 kHz)",
          group="integration", integer=True, live=False),
)


def rig_params(d: LimsDescription) -> tuple[Param, ...]:
    """Every rig parameter of a run on the robot file `d`."""
    return (*LIMIT_PARAMS, *load_params(d), *truth_params(d), *nonideal_params(d), *DISTURBANCE_PARAMS,
            *INTEGRATION_PARAMS)
