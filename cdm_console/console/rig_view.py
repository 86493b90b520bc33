"""While a calibration moves the rig, the 3D view and the live plots show that rig, not the live run.

The wizard's procedures drive their own LIMS elbow simulation (the rig), stepped by the
Calibrate tab's worker; the live run goes on behind it. Each frame the console asks the tab for
the rig's frame: the scene is posed from it and the rig's samples go into a history of their
own, drawn by charts made for that rig. When the procedure stops moving the rig, the console
goes back to the live run's frame and charts.
"""

from __future__ import annotations

from collections.abc import Callable

from cdm_console.console.history import SignalHistory
from cdm_console.sim.simulation import PlotSpec, Snapshot

Rig = Callable[[], "tuple[int, Snapshot, tuple[PlotSpec, ...]] | None"]
"""The Calibrate tab's `rig`: (the rig's id, its frame, its plots), or None while nothing moves."""

SHOWING = "The 3D view and the live plots show the calibration rig (the live run goes on behind it)."
BACK = "The 3D view and the live plots show the live run again."


class RigView:
    """The rig being followed: its latest frame and the history of its plotted signals."""

    def __init__(self, rig: Rig) -> None:
        self._rig = rig
        self.following: int | None = None
        """The id of the rig followed (None: the live run is shown)."""
        self.frame: Snapshot | None = None
        self.specs: tuple[PlotSpec, ...] = ()
        self.history = SignalHistory(())

    def update(self, *, allowed: bool = True) -> str | None:
        """Take the rig's newest frame; 'new' when a rig (another one) is now followed, 'gone' when none is.

        Not `allowed` (another robot is shown): nothing is followed.
        """
        found = self._rig() if allowed else None
        if found is None:
            if self.following is None:
                return None
            self.following, self.frame = None, None
            return "gone"
        rig_id, frame, specs = found
        change = None
        if rig_id != self.following:
            self.following, self.specs = rig_id, specs
            self.history = SignalHistory(name for spec in specs for name in spec.signals)
            change = "new"
        if self.frame is None or frame.t > self.frame.t:
            self.history.append(frame.t, frame.signals)
        self.frame = frame
        return change
