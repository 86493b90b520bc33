"""Where the camera starts: the whole robot, its cables and paths inside the 3D view.

The view is a narrow canvas between the control panel and the plots (about 430 x 760 px at the
default 1280 x 760 layout), so the fit uses the view's aspect ratio, not only the scene's size.
"""

from __future__ import annotations

import math

import numpy as np
import viser

from cdm_console.sim.simulation import Snapshot

#: Width / height of the 3D view in the default layout: the canvas between both docked panels.
DEFAULT_ASPECT = 0.56
#: viser's default vertical field of view, rad.
DEFAULT_FOV = math.radians(75.0)
#: Room left around the cables and paths, as a fraction of their size (link visuals reach beyond).
MARGIN = 1.3
#: The camera sits slightly above the robot's x-z plane, looking along +y.
ELEVATION = math.radians(7.0)


def scene_points(snapshot: Snapshot) -> np.ndarray:
    """(N, 3) world points the view must hold: cables, tip, paths and the world origin."""
    points = [np.asarray(c.points_world_m).reshape(-1, 3) for c in snapshot.cables]
    points += [np.asarray(p.points_world_m).reshape(-1, 3) for p in snapshot.paths]
    if snapshot.tip_world_m is not None:
        points.append(np.asarray(snapshot.tip_world_m).reshape(1, 3))
    return np.vstack([*points, np.zeros((1, 3))])


def fit_view(points: np.ndarray, aspect: float, fov_rad: float) -> tuple[np.ndarray, np.ndarray]:
    """(look_at, position) of a camera looking along +y that shows every point of the x-z box.

    The distance is the larger of what the box's width needs in the horizontal field of view and
    what its height needs in the vertical one.
    """
    low, high = points.min(axis=0), points.max(axis=0)
    centre = 0.5 * (low + high)
    half_width = max(0.5 * float(high[0] - low[0]), 0.05)
    half_height = max(0.5 * float(high[2] - low[2]), 0.05)
    tan_v = math.tan(0.5 * fov_rad)
    tan_h = tan_v * aspect
    distance = MARGIN * max(half_width / tan_h, half_height / tan_v) + 0.5 * float(high[1] - low[1])
    offset = distance * np.array([0.0, -math.cos(ELEVATION), math.sin(ELEVATION)])
    return centre, centre + offset


def frame_camera(server: viser.ViserServer, snapshot: Snapshot) -> None:
    """Frame the robot for new tabs (default layout) and move every open tab's camera to it."""
    points = scene_points(snapshot)
    look_at, position = fit_view(points, DEFAULT_ASPECT, DEFAULT_FOV)
    server.initial_camera.look_at = tuple(look_at)
    server.initial_camera.position = tuple(position)
    server.initial_camera.up = (0.0, 0.0, 1.0)
    for client in server.get_clients().values():
        camera = client.camera
        look_at, position = fit_view(points, camera.aspect, camera.fov)
        with client.atomic():  # position first: setting it moves look_at along (viser's CameraHandle)
            camera.up_direction = (0.0, 0.0, 1.0)
            camera.position = tuple(position)
            camera.look_at = tuple(look_at)
