"""`step_many` for the simulations whose built-in controllers have a compiled tick (the LIMS elbow, the CDSM)."""

from __future__ import annotations

from cdm_console.sim.param_changes import ParamChanges
from cdm_console.sim.simulation import Health


class SteppedInBatches:
    """n ticks in compiled calls where the run allows it, else n calls of `step`. The host simulation provides
    `step`, `_follow` (what applied parameter changes rebuild) and `_run_compiled`."""

    health: Health
    changes: ParamChanges
    t: float

    def _run_compiled(self, n: int) -> bool:
        """Advance by up to n ticks in the compiled tick, checking the run's health; False (nothing done) where the
        run cannot take it (a plug-in controller, a dragged tip, ...)."""
        raise NotImplementedError(f"{type(self).__name__} has no compiled tick")

    def step_many(self, n: int) -> None:
        """n control ticks, as n calls of `step` (bit for bit): compiled where the run allows it, else tick by
        tick; none after a divergence."""
        if not self.health.ok or n <= 0:
            return
        self._follow(self.changes.apply(self.t))  # type: ignore[attr-defined]
        if self._run_compiled(n):
            return
        for _ in range(n):
            self.step()  # type: ignore[attr-defined]
            if not self.health.ok:
                return
