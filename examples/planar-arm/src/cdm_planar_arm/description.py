"""The robot file (robot.yaml beside the URDF), read and checked once: one line per problem."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from cdm_console.api import RobotFileError, load_yaml

ROBOT_FILE = Path(__file__).resolve().parent / "robot" / "robot.yaml"


def _get(raw: dict[str, Any], path: Path, key: str, length: int | None = None) -> Any:
    """raw[a][b] for key 'a.b'; positive numbers (or a list of `length` of them), else one line naming it."""
    value: Any = raw
    for part in key.split("."):
        if not isinstance(value, dict) or part not in value:
            raise RobotFileError(f"{path}: {key}: missing")
        value = value[part]
    values = value if length is not None else [value]
    if (length is not None and (not isinstance(value, list) or len(value) != length)) or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and v >= 0 for v in values):
        expected = f"a list of {length} non-negative numbers" if length is not None else "a non-negative number"
        raise RobotFileError(f"{path}: {key}: expected {expected}, got {value!r}")
    return np.array(value, dtype=float) if length is not None else float(value)


def _drum_positions(raw: dict[str, Any], path: Path) -> np.ndarray:
    value = (raw.get("cables") or {}).get("motor_drum_position_m")
    try:
        positions = np.array(value, dtype=float)
    except (TypeError, ValueError):
        positions = np.zeros(0)
    if positions.shape != (2, 3):
        raise RobotFileError(f"{path}: cables.motor_drum_position_m: expected two [x, y, z] points, got {value!r}")
    return positions


@dataclass(frozen=True)
class PlanarArmDescription:
    """Everything robot.yaml says, in SI units; `truth` is for the plant only."""

    path: Path
    title: str
    urdf_path: Path
    joints: tuple[str, str]
    tip_frame: str
    control_dt: float
    plant_substeps: int
    pulley_radius_m: np.ndarray
    drum_radius_m: np.ndarray
    drum_position_m: np.ndarray
    """(2, 3) motor drum centres, each in the frame of the link before its joint (m)."""
    pretension_n: float
    slack_warning_n: float
    nominal_stiffness_n_per_m: float
    motor_inertia_kgm2: float
    motor_viscous_nms: float
    nominal_masses_kg: np.ndarray
    truth: dict[str, float]
    gains: dict[str, Any]
    experiments: dict[str, dict[str, Any]]


def load_description(path: Path = ROBOT_FILE) -> PlanarArmDescription:
    """Read and check robot.yaml; RobotFileError names the file and the field on any problem."""
    raw = load_yaml(path)
    urdf = path.parent / str(raw.get("urdf", ""))
    if not urdf.is_file():
        raise RobotFileError(f"{path}: urdf: file {urdf} not found")
    joints = raw.get("joints")
    if not (isinstance(joints, list) and len(joints) == 2 and all(isinstance(j, str) for j in joints)):
        raise RobotFileError(f"{path}: joints: expected two URDF joint names, got {joints!r}")
    experiments = raw.get("experiments")
    if not isinstance(experiments, dict) or not experiments:
        raise RobotFileError(f"{path}: experiments: expected at least one experiment")
    for name in experiments:
        for key in ("duration_s", "move_time_s"):
            _get(raw, path, f"experiments.{name}.{key}")
        for key in ("start_deg", "target_deg"):
            value = experiments[name].get(key)
            if not (isinstance(value, list) and len(value) == 2 and all(isinstance(v, (int, float)) for v in value)):
                raise RobotFileError(f"{path}: experiments.{name}.{key}: expected two angles in degrees, got {value!r}")
    return PlanarArmDescription(
        path=path,
        title=str(raw.get("title", "planar arm")),
        urdf_path=urdf,
        joints=(joints[0], joints[1]),
        tip_frame=str(raw.get("tip_frame", "tip")),
        control_dt=1.0 / _get(raw, path, "control_hz"),
        plant_substeps=int(_get(raw, path, "plant_substeps")),
        pulley_radius_m=_get(raw, path, "cables.joint_pulley_radius_m", 2),
        drum_radius_m=_get(raw, path, "cables.motor_drum_radius_m", 2),
        drum_position_m=_drum_positions(raw, path),
        pretension_n=_get(raw, path, "cables.pretension_n"),
        slack_warning_n=_get(raw, path, "cables.slack_warning_n"),
        nominal_stiffness_n_per_m=_get(raw, path, "cables.stiffness_n_per_m"),
        motor_inertia_kgm2=_get(raw, path, "motors.inertia_kgm2"),
        motor_viscous_nms=_get(raw, path, "motors.viscous_nms"),
        nominal_masses_kg=_get(raw, path, "nominal.link_masses_kg", 2),
        truth={"cable_stiffness_n_per_m": _get(raw, path, "plant_truth.cable_stiffness_n_per_m"),
               "joint_damping_nms": _get(raw, path, "plant_truth.joint_damping_nms")},
        gains={"kp": _get(raw, path, "gains.kp_nm_per_rad", 2), "kd": _get(raw, path, "gains.kd_nms_per_rad", 2),
               "motor_kp": _get(raw, path, "gains.motor_kp_nm_per_rad"),
               "motor_kd": _get(raw, path, "gains.motor_kd_nms_per_rad"),
               "torque_limit": _get(raw, path, "gains.torque_limit_nm", 2)},
        experiments=experiments,
    )
