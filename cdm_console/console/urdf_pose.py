"""Posing a `ViserUrdf`'s joint frames in closed form: what its `update_cfg` sends, for a fraction of the cost.

viser's `update_cfg` runs yourdfpy's forward kinematics through trimesh's scene graph, converts each
joint's matrix to a quaternion and compares every pose numerically, 0.5-1 ms a call for two joints.
A joint's pose relative to its parent is its origin times its motion (a rotation about its axis, or a
translation along it; mimic joints follow their joint as yourdfpy has them), so each frame's pose is
one quaternion product. A frame is sent only when its pose changed (none while the robot stands still).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import viser.transforms as tf

from cdm_console.console.viser_hooks import set_pose, urdf_joint_frames

Quaternion = tuple[float, float, float, float]
Vector = tuple[float, float, float]


def _product(a: Quaternion, b: Quaternion) -> Quaternion:
    """The Hamilton product a b (wxyz)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


class _Joint:
    """One joint frame: its origin (rotation as a quaternion, translation) and how it moves."""

    def __init__(self, joint: Any, frame: Any, scale: float, actuated: Sequence[str]) -> None:
        origin = np.eye(4) if joint.origin is None else np.asarray(joint.origin, dtype=float)
        self.frame = frame
        self.rotation: Quaternion = tuple(float(v) for v in tf.SO3.from_matrix(origin[:3, :3]).wxyz)  # type: ignore[assignment]
        self.rotation_matrix = origin[:3, :3]
        self.translation = origin[:3, 3] * scale
        self.position: Vector = tuple(float(v) for v in self.translation)  # type: ignore[assignment]
        """The frame's position where its joint does not move it (all but a prismatic joint)."""
        self.scale = scale
        self.kind = joint.type if joint.type in ("revolute", "continuous", "prismatic") else "fixed"
        axis = np.asarray(joint.axis if joint.axis is not None else (1.0, 0.0, 0.0), dtype=float)
        self.axis = axis / np.linalg.norm(axis)
        self.index, self.multiplier, self.offset = None, 1.0, 0.0
        if joint.mimic is not None:  # as yourdfpy: q = multiplier q_joint + offset (0 + offset if not actuated)
            self.index = actuated.index(joint.mimic.joint) if joint.mimic.joint in actuated else None
            self.multiplier, self.offset = float(joint.mimic.multiplier), float(joint.mimic.offset)
        elif joint.name in actuated:
            self.index = actuated.index(joint.name)
        self.shown: tuple[Quaternion, Vector] | None = None

    def pose(self, cfg: Sequence[float]) -> tuple[Quaternion, Vector]:
        """(wxyz, position) of the frame relative to its parent at configuration `cfg`."""
        q = (cfg[self.index] if self.index is not None else 0.0) * self.multiplier + self.offset
        if self.kind == "prismatic":
            position = self.translation + self.rotation_matrix @ (q * self.axis) * self.scale
            return self.rotation, tuple(float(v) for v in position)  # type: ignore[return-value]
        if self.kind == "fixed":
            return self.rotation, self.position
        s = math.sin(0.5 * q)
        motion = (math.cos(0.5 * q), s * self.axis[0], s * self.axis[1], s * self.axis[2])
        return _product(self.rotation, motion), self.position


class UrdfPose:
    """Poses the joint frames of one `ViserUrdf` from its actuated joints' values."""

    def __init__(self, urdf: Any) -> None:
        joints, frames, scale = urdf_joint_frames(urdf)
        actuated = list(urdf.get_actuated_joint_names())
        self._joints = [_Joint(joint, frame, scale, actuated) for joint, frame in zip(joints, frames, strict=True)]
        self._cfg: tuple[float, ...] | None = None

    def update(self, cfg: Sequence[float]) -> None:
        """Pose every frame for `cfg` (one value per actuated joint, in `get_actuated_joint_names` order)."""
        cfg = tuple(float(v) for v in cfg)
        if cfg == self._cfg:
            return
        self._cfg = cfg
        for joint in self._joints:
            wxyz, position = joint.pose(cfg)
            shown = joint.shown
            set_pose(joint.frame, wxyz=wxyz if shown is None or shown[0] != wxyz else None,
                     position=position if shown is None or shown[1] != position else None)
            joint.shown = (wxyz, position)
