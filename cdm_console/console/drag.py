"""The tip drag handle: a sphere on the link tip the operator grabs and pulls through a spring.

While it is held, the pointer's point (on the camera-facing plane through the grab point) is the
spring's far end; the spring and the force it applies are drawn. Releasing it lets the link go.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import viser

from cdm_console.console.viser_hooks import set_pose

HANDLE_RGB = (255, 140, 0)
DragCallback = Callable[[np.ndarray | None], None]


class DragHandle:
    """The grab sphere, the spring line to the pointer and the applied-force label."""

    def __init__(self, scene: viser.SceneApi, on_drag: DragCallback, *, radius_m: float = 0.014) -> None:
        self._on_drag = on_drag
        self.grabbed = False
        self.sphere = scene.add_icosphere("/drag/handle", radius_m, HANDLE_RGB)
        self._target = scene.add_icosphere("/drag/target", 0.5 * radius_m, HANDLE_RGB, opacity=0.6, visible=False)
        self._spring = scene.add_line_segments(
            "/drag/spring", np.zeros((1, 2, 3)), HANDLE_RGB, thickness=0.003, visible=False
        )
        self._label = scene.add_label("/drag/force", "", visible=False, font_screen_scale=0.8)
        # async: viser awaits async callbacks in order, so "end" can never overtake an "update".
        self.sphere.on_drag("left")(self._dragged)

    async def _dragged(self, event: viser.SceneNodeDragEvent) -> None:
        if event.phase == "end":
            self.grabbed = False
            self._on_drag(None)
        else:
            self.grabbed = True
            self._on_drag(np.asarray(event.end_position, dtype=float))

    def draw(self, tip_world_m: np.ndarray | None, target_world_m: np.ndarray | None,
             force_world_n: np.ndarray | None) -> None:
        """Put the sphere on the tip; show the spring and its force while the tip is pulled."""
        if tip_world_m is None:
            self.sphere.visible = False
            return
        set_pose(self.sphere, position=tip_world_m)
        if not self.sphere.visible:
            self.sphere.visible = True
        if target_world_m is None:
            for node in (self._target, self._spring, self._label):
                node.visible = False
            return
        set_pose(self._target, position=target_world_m)
        self._spring.points = np.array([[tip_world_m, target_world_m]], dtype=np.float32)
        set_pose(self._label, position=target_world_m)
        magnitude = 0.0 if force_world_n is None else float(np.linalg.norm(force_world_n))
        self._label.text = f"pull {magnitude:.1f} N"
        for node in (self._target, self._spring, self._label):
            node.visible = True  # shown only once filled and placed

    def remove(self) -> None:
        """Remove the handle's nodes."""
        for node in (self.sphere, self._target, self._spring, self._label):
            node.remove()
