"""A translucent second copy of the robot, posed from `Snapshot.ghost_joint_angles_rad` (e.g. the target)."""

from __future__ import annotations

from pathlib import Path

import viser
from viser.extras import ViserUrdf

from cdm_console.console.urdf_pose import UrdfPose

#: Colour and opacity of the ghost's links.
GHOST_RGBA = (0.35, 0.55, 1.0, 0.3)


class GhostRobot:
    """Hidden until a snapshot carries a ghost pose; shown and posed while it does."""

    def __init__(self, server: viser.ViserServer, urdf: Path) -> None:
        self._frame = server.scene.add_frame("/ghost", show_axes=False, visible=False)
        self._urdf = ViserUrdf(server, urdf, root_node_name="/ghost", mesh_color_override=GHOST_RGBA)
        self._joint_names = self._urdf.get_actuated_joint_names()
        self._posed = UrdfPose(self._urdf)
        self._pose: tuple[float, ...] | None = None
        """The pose drawn last (None: hidden); a frame that changes nothing sends nothing."""

    @property
    def visible(self) -> bool:
        """Whether the ghost is drawn now."""
        return self._pose is not None

    def draw(self, angles_rad: dict[str, float] | None) -> None:
        """Pose the ghost, or hide it when there is no ghost pose."""
        pose = None if angles_rad is None else tuple(angles_rad.get(name, 0.0) for name in self._joint_names)
        if pose == self._pose:
            return
        if pose is not None:
            self._posed.update(pose)
        if (pose is None) != (self._pose is None):
            self._frame.visible = pose is not None
        self._pose = pose

    def remove(self) -> None:
        """Remove the ghost (before another robot is shown)."""
        self._frame.remove()
