"""Replaying a session: the state at any time t, and a playback clock with a speed factor.

The console's Sessions tab owns one `Replay` per loaded session. It calls `advance(wall_dt)` from
its render loop, draws `snapshot()` in the 3D scene and moves its timeline scrubber to `t`; the
scrubber itself calls `seek`. Nothing here knows about viser.
"""

from __future__ import annotations

import numpy as np

from cdm_console.sessions.session import Session
from cdm_console.sim.simulation import Snapshot

#: Allowed playback speeds (× real time).
SPEED_RANGE = (0.1, 10.0)


class Replay:
    """A playback position in one session, with play/pause and a speed factor."""

    def __init__(self, session: Session) -> None:
        self.session = session.require_rows("replay")
        self.t_start = float(session.t[0])
        self.t_end = float(session.t[-1])
        self.t = self.t_start
        self.speed = 1.0
        self.playing = False

    def seek(self, t: float) -> float:
        """Jump to sim time `t` (clamped to the recording); returns the new position."""
        self.t = min(max(float(t), self.t_start), self.t_end)
        return self.t

    def set_speed(self, speed: float) -> None:
        """Set the playback speed; refuses values outside `SPEED_RANGE` with a message."""
        low, high = SPEED_RANGE
        if not (low <= speed <= high):
            raise ValueError(f"replay speed {speed:g} is out of range [{low:g}, {high:g}] x")
        self.speed = float(speed)

    def play(self) -> None:
        """Start playing (from the beginning if at the end)."""
        if self.t >= self.t_end:
            self.t = self.t_start
        self.playing = True

    def pause(self) -> None:
        """Stop at the current position."""
        self.playing = False

    def advance(self, wall_dt: float) -> float:
        """Move forward by `wall_dt` seconds of wall time × speed if playing; stops at the end."""
        if self.playing:
            self.seek(self.t + wall_dt * self.speed)
            if self.t >= self.t_end:
                self.playing = False
        return self.t

    def snapshot(self, t: float | None = None) -> Snapshot | None:
        """The frame the console drew at `t` (default: now), or None if no frames were kept."""
        frames = self.session.frames
        if not len(frames):
            return None
        return frames.snapshot(frames.index_at(self.t if t is None else t))


def frame_series(
    session: Session, signals: tuple[str, ...], until_s: float, max_points: int = 500
) -> tuple[np.ndarray, ...]:
    """(time since start, each signal…) of the recorded frames up to `until_s` after the start, thinned.

    These are the console's plot signals as they were drawn; a signal the session lacks is NaN.
    """
    frames = session.frames
    if not len(frames):
        return (np.zeros(0), *(np.zeros(0) for _ in signals))
    t = frames.t - session.t[0]
    n = int(np.searchsorted(t, until_s + 1e-9, side="right"))
    stride = max(1, -(-n // max_points))
    keep = np.arange(n)[::-1][::stride][::-1]  # thin from the newest so the latest value is drawn
    columns = [frames.signal(name)[keep] if name in frames.signals else np.full(keep.size, np.nan) for name in signals]
    return (t[keep], *columns)
