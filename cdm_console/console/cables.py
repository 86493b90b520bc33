"""Cables drawn as tension-coloured polylines, each with a label giving its tension.

The colour comes from the fixed map in `colormap`; a cable below its low limit is drawn thicker
and its label says so, a slack cable is grey and labelled SLACK.
"""

from __future__ import annotations

import numpy as np
import viser

from cdm_console.console.colormap import tension_rgb, tension_state
from cdm_console.console.viser_hooks import set_points, set_pose
from cdm_console.sim.simulation import CableView

THICKNESS_M = {"ok": 0.004, "low": 0.007, "slack": 0.007}
SUFFIX = {"ok": "", "low": " < F₀", "slack": " SLACK"}


def segments(points_world_m: np.ndarray) -> np.ndarray:
    """(N, 3) polyline → (N−1, 2, 3) line segments."""
    p = np.asarray(points_world_m, dtype=np.float32)
    return np.repeat(p, 2, axis=0)[1:-1].reshape(-1, 2, p.shape[1])  # p0 p1, p1 p2, ...: one copy


def _colors(rgb: tuple[int, int, int], shape: tuple[int, ...]) -> np.ndarray:
    """One colour for every segment end of a line."""
    return np.broadcast_to(np.asarray(rgb, dtype=np.uint8), shape).copy()


def cable_label(cable: CableView) -> str:
    """'F1 18.8 N', flagged when low or slack."""
    return f"{cable.name} {cable.tension_n:.1f} N{SUFFIX[tension_state(cable.tension_n, cable.low_limit_n)]}"


class CableLines:
    """One line-segment node and one label per cable name, updated in place every frame."""

    def __init__(self, scene: viser.SceneApi, root: str = "/cables") -> None:
        self._scene = scene
        self._root = root
        self._lines: dict[str, viser.LineSegmentsHandle] = {}
        self._labels: dict[str, viser.LabelHandle] = {}
        self._shown: dict[str, tuple[str, tuple[int, int, int], str]] = {}

    def draw(self, cables: tuple[CableView, ...]) -> None:
        """Show these cables (creating their nodes on first sight)."""
        for cable in cables:
            segs = segments(cable.points_world_m)
            state = tension_state(cable.tension_n, cable.low_limit_n)
            rgb = tension_rgb(cable.tension_n, cable.low_limit_n, cable.high_limit_n)
            text = cable_label(cable)
            anchor = segs[len(segs) // 2].mean(axis=0)
            line = self._lines.get(cable.name)
            if line is None or line.points.shape != segs.shape:
                if line is not None:
                    line.remove()
                self._lines[cable.name] = self._scene.add_line_segments(
                    f"{self._root}/{cable.name}", segs, _colors(rgb, segs.shape), thickness=THICKNESS_M[state]
                )
                self._labels[cable.name] = self._scene.add_label(
                    f"{self._root}/{cable.name}_label", text, position=anchor, font_screen_scale=0.7
                )
                self._shown[cable.name] = (state, rgb, text)
                continue
            set_points(line, segs)
            label = self._labels[cable.name]
            set_pose(label, position=anchor)
            shown_state, shown_rgb, shown_text = self._shown[cable.name]
            # Each property only when it changed: the label's tension changes far more often than its colour.
            if rgb != shown_rgb:
                line.colors = _colors(rgb, segs.shape)
            if state != shown_state:
                line.thickness = THICKNESS_M[state]
            if text != shown_text:
                label.text = text
            self._shown[cable.name] = (state, rgb, text)

    def remove(self) -> None:
        """Remove every cable node."""
        for handle in [*self._lines.values(), *self._labels.values()]:
            handle.remove()
        self._lines.clear()
        self._labels.clear()
        self._shown.clear()
