"""Scene props that are not part of the robot's URDF: the load hanging at the tip and obstacles."""

from __future__ import annotations

import numpy as np
import viser

from cdm_console.sim.simulation import ObstacleView

LOAD_RGB = (70, 70, 80)
STICK_RGB = (160, 110, 60)
BROKEN_RGB = (200, 60, 60)


class TipLoad:
    """A weight drawn below the tip whose size follows its mass (a steel ball of that mass)."""

    def __init__(self, scene: viser.SceneApi) -> None:
        self._ball = scene.add_icosphere("/props/load", 0.02, LOAD_RGB, visible=False)
        self._label = scene.add_label("/props/load_label", "", visible=False, font_screen_scale=0.7)
        self._mass = 0.0

    def draw(self, tip_world_m: np.ndarray | None, mass_kg: float) -> None:
        """Hang `mass_kg` at the tip (hidden when there is none)."""
        if tip_world_m is None or mass_kg <= 0.0:
            self._ball.visible = self._label.visible = False
            return
        radius = (3.0 * mass_kg / (4.0 * np.pi * 7800.0)) ** (1.0 / 3.0)
        if mass_kg != self._mass:
            self._ball.scale = radius / 0.02
            self._label.text = f"load {mass_kg:g} kg"
            self._mass = mass_kg
        centre = np.asarray(tip_world_m) + np.array([0.0, 0.0, -radius])
        self._ball.position = centre
        self._label.position = centre + np.array([radius, 0.0, 0.0])
        self._ball.visible = self._label.visible = True  # shown only once filled and placed

    def remove(self) -> None:
        """Remove the load's nodes."""
        self._ball.remove()
        self._label.remove()


class Obstacles:
    """Each obstacle as a thick segment labelled with the force on it; a broken one turns red."""

    def __init__(self, scene: viser.SceneApi) -> None:
        self._scene = scene
        self._lines: dict[str, viser.LineSegmentsHandle] = {}
        self._labels: dict[str, viser.LabelHandle] = {}

    def draw(self, obstacles: tuple[ObstacleView, ...]) -> None:
        """Show these obstacles; hide ones no longer present."""
        present = {o.name for o in obstacles}
        for name in self._lines.keys() - present:
            self._lines[name].visible = self._labels[name].visible = False
        for o in obstacles:
            points = np.asarray(o.points_world_m, dtype=np.float32).reshape(1, 2, 3)
            if o.name not in self._lines:
                self._lines[o.name] = self._scene.add_line_segments(
                    f"/props/{o.name}", points, STICK_RGB, thickness=0.004
                )
                self._labels[o.name] = self._scene.add_label(f"/props/{o.name}_label", "", font_screen_scale=0.7)
            line, label = self._lines[o.name], self._labels[o.name]
            line.points = points
            line.colors = np.broadcast_to(np.asarray(BROKEN_RGB if o.broken else STICK_RGB, np.uint8), points.shape)
            label.position = points[0, 1]
            label.text = f"{o.name} BROKEN" if o.broken else f"{o.name} {o.force_n:.1f}/{o.break_force_n:g} N"
            line.visible = label.visible = True  # shown only once filled and placed

    def remove(self) -> None:
        """Remove every obstacle node."""
        for handle in [*self._lines.values(), *self._labels.values()]:
            handle.remove()
        self._lines.clear()
        self._labels.clear()
