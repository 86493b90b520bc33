"""The 3D view of one robot: links from the URDF, cables, the tip handle, the load and obstacles.

The scene knows nothing about the simulation: `draw` takes a `Snapshot` (and the point the
operator is pulling toward) and poses everything from it. It is rebuilt only when the robot changes.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import viser
import yaml
from viser.extras import ViserUrdf

from cdm_console.console.cables import CableLines
from cdm_console.console.drag import DragCallback, DragHandle
from cdm_console.console.ghost import GhostRobot
from cdm_console.console.paths import PathLines
from cdm_console.console.props import Obstacles, TipLoad
from cdm_console.console.urdf_pose import UrdfPose
from cdm_console.registry import ROBOTS_DIR, RobotKit
from cdm_console.sim.simulation import Snapshot


def urdf_path(kit: RobotKit, robots_dir: Path = ROBOTS_DIR) -> Path:
    """The kit's URDF: its `urdf_path` if it has one, else what `robots/<name>/robot.yaml` names."""
    explicit = getattr(kit, "urdf_path", None)
    if explicit is not None:
        return Path(explicit)
    folder = robots_dir / kit.name
    robot_file = folder / "robot.yaml"
    name = f"{kit.name}.urdf"
    if robot_file.exists():
        name = (yaml.safe_load(robot_file.read_text()) or {}).get("urdf", name)
    return folder / name


class RobotScene:
    """Everything drawn in 3D for one robot."""

    def __init__(self, server: viser.ViserServer, urdf: Path, on_drag: DragCallback) -> None:
        scene = server.scene
        self._frame = scene.add_frame("/robot", show_axes=False)
        self._urdf = ViserUrdf(server, urdf, root_node_name="/robot")
        self._joint_names = self._urdf.get_actuated_joint_names()
        self._pose = UrdfPose(self._urdf)
        self._ghost = GhostRobot(server, urdf)
        self._cables = CableLines(scene)
        self._paths = PathLines(scene)
        self._props = TipLoad(scene)
        self._obstacles = Obstacles(scene)
        self.drag = DragHandle(scene, on_drag)
        self.frames_drawn = 0

    def draw(self, snapshot: Snapshot, drag_target_world_m: np.ndarray | None) -> None:
        """Pose the robot and every prop from one snapshot."""
        angles = snapshot.joint_angles_rad
        self._pose.update([angles.get(name, 0.0) for name in self._joint_names])
        self._ghost.draw(snapshot.ghost_joint_angles_rad)
        self._cables.draw(snapshot.cables)
        self._paths.draw(snapshot.paths)
        self._props.draw(snapshot.tip_world_m, snapshot.tip_load_kg)
        self._obstacles.draw(snapshot.obstacles)
        self.drag.draw(snapshot.tip_world_m, drag_target_world_m, snapshot.drag_force_world_n)
        self.frames_drawn += 1

    def show_links(self, visible: bool) -> None:
        """Show or hide the URDF's links (cables, pulley routing and props stay)."""
        self._urdf.show_visual = visible

    def remove(self) -> None:
        """Remove the robot and its props (before another robot is shown)."""
        self.drag.remove()
        self._obstacles.remove()
        self._props.remove()
        self._cables.remove()
        self._paths.remove()
        self._ghost.remove()
        self._frame.remove()  # takes the URDF's frames and meshes with it
