"""The LIMS elbow robot file: the immutable description loaded from it (its schema: `model/lims/schema.py`).

The description keeps three kinds of numbers apart: the mechanism as built (geometry, link,
cables, actuator, sensors, rates), what controllers may know (`nominal`) and what only the
simulated plant may read (`plant_truth`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cdm_console.model.robot_file import RobotFileError, load_validated


@dataclass(frozen=True)
class LinkInertia:
    """Mass, CoM distance from the rolling circle's centre, and inertia about the CoM (SI)."""

    mass_kg: float
    com_distance_m: float
    inertia_com_kgm2: float


@dataclass(frozen=True)
class LimsDescription:
    """Everything the robot file says about the LIMS elbow, in SI units."""

    path: Path
    urdf_path: Path
    title: str
    d_m: float
    h_m: float
    n_segments: int
    rho_m: float
    tip_distance_m: float
    link: LinkInertia
    stiffness_n_per_m: float
    pretension_n: float
    slack_limit_n: float
    drum_inertia_kgm2: float
    joint_encoder_bits: int
    tension_resolution_n: float
    motor_encoder_counts: int
    joint_loop_hz: float
    drive_hz: float
    plant_hz: float
    nominal_link: LinkInertia
    nominal_stiffness_n_per_m: float
    truth: dict[str, float]
    """Plant-only truth (SI): damping, true_fkin_scale/offset/ripple, motor_offset."""
    controller_presets: dict[str, dict[str, Any]]
    experiments: dict[str, dict[str, Any]]


def load_lims_description(path: Path) -> LimsDescription:
    """Load and validate a LIMS elbow robot file."""
    raw = load_validated(path, "cdm_console.model.lims.schema:SCHEMA")
    geometry, sensors, rates = raw["geometry"], raw["sensors"], raw["rates"]
    urdf_path = path.parent / raw["urdf"]
    if not urdf_path.is_file():
        raise RobotFileError(f"{path}: urdf: file {urdf_path} not found")
    nominal = raw["nominal"]
    return LimsDescription(
        path=path,
        urdf_path=urdf_path,
        title=raw["title"],
        d_m=geometry["d"],
        h_m=geometry["h"],
        n_segments=int(geometry["n"]),
        rho_m=geometry["rho"],
        tip_distance_m=geometry["tip_distance"],
        link=LinkInertia(raw["link"]["mass"], raw["link"]["com_distance"], raw["link"]["inertia_com"]),
        stiffness_n_per_m=raw["cables"]["stiffness"],
        pretension_n=raw["cables"]["pretension"],
        slack_limit_n=raw["cables"]["slack_limit"],
        drum_inertia_kgm2=raw["actuator"]["drum_inertia"],
        joint_encoder_bits=int(sensors["joint_encoder_bits"]),
        tension_resolution_n=sensors["tension_resolution"],
        motor_encoder_counts=int(sensors["motor_encoder_counts"]),
        joint_loop_hz=rates["joint_loop"],
        drive_hz=rates["drive"],
        plant_hz=rates["plant"],
        nominal_link=LinkInertia(nominal["mass"], nominal["com_distance"], nominal["inertia_com"]),
        nominal_stiffness_n_per_m=nominal["stiffness"],
        truth=dict(raw["plant_truth"]),
        controller_presets=raw["controllers"],
        experiments=raw["experiments"],
    )
