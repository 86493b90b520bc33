"""The starting camera holds the whole robot in the narrow 3D view between the panels."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cdm_console.console.framing import DEFAULT_ASPECT, DEFAULT_FOV, MARGIN, fit_view, scene_points
from cdm_console.registry import get_kit, robot_names


def _normalised(points: np.ndarray, look_at: np.ndarray, position: np.ndarray, aspect: float,
                fov: float) -> np.ndarray:
    """(N, 2) image coordinates of a pinhole camera at `position` aimed at `look_at` (z up): +-1 at the edges."""
    forward = (look_at - position) / np.linalg.norm(look_at - position)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    rel = points - position
    depth = rel @ forward
    tan_v = math.tan(0.5 * fov)
    return np.column_stack([(rel @ right) / depth / (tan_v * aspect), (rel @ up) / depth / tan_v])


@pytest.mark.parametrize("robot", robot_names())
@pytest.mark.parametrize("aspect", [DEFAULT_ASPECT, 1.0, 1.8])
def test_every_robot_fits_the_view(robot: str, aspect: float) -> None:
    kit = get_kit(robot)
    sim = kit.build(kit.default_experiment, kit.default_controller)
    for _ in range(5):
        sim.step()
    points = scene_points(sim.snapshot())
    look_at, position = fit_view(points, aspect, DEFAULT_FOV)
    image = _normalised(points, look_at, position, aspect, DEFAULT_FOV)
    assert np.abs(image).max() < 1.0  # everything inside, with room to spare ...
    assert np.abs(image).max() > 0.8 / MARGIN  # ... but not lost in the middle of the view
    assert position[1] < look_at[1]  # looking along +y at the arms' x-z plane


def test_a_narrow_view_moves_the_camera_back() -> None:
    points = np.array([[-1.0, 0.0, -0.2], [1.0, 0.0, 0.2]])  # wide and flat
    _, narrow = fit_view(points, 0.5, DEFAULT_FOV)
    _, wide = fit_view(points, 2.0, DEFAULT_FOV)
    assert -narrow[1] == pytest.approx(4.0 * -wide[1], rel=0.05)  # width-bound: distance ~ 1/aspect
