"""The one guard every GUI callback goes through: a failure is shown on the notice line, never only logged.

A callback that raises one of its expected refusals (a bad value, a missing session) shows the
refusal to the tab that acted; anything else is an unexpected failure: its traceback goes to the
server log and one line naming what failed goes to the notice line, and the console carries on
(viser would otherwise print the traceback and the operator would see nothing happen).
"""

from __future__ import annotations

import sys
import traceback
from collections.abc import Callable

import viser

from cdm_console.params import ParamError

Refused = Callable[[str, "viser.ClientHandle | None"], None]
"""Show a refusal message (to the client that acted, when known)."""
Callback = Callable[[viser.GuiEvent], object]

REFUSALS: tuple[type[Exception], ...] = (ParamError,)
"""Refusals every callback may raise: shown as such, not as failures."""


def guarded(action: Callback, refuse: Refused, *, what: str,
            refusals: tuple[type[Exception], ...] = ()) -> Callable[[viser.GuiEvent], None]:
    """`action` as a widget callback that never lets an exception escape into the server log alone.

    `what` names the action for the operator ("Switching the robot"); `refusals` are the
    exception types that are expected answers (shown as their message).
    """

    def run(event: viser.GuiEvent) -> None:
        client = getattr(event, "client", None)
        try:
            action(event)
        except (*REFUSALS, *refusals) as error:
            refuse(str(error), client)
        except Exception as error:
            traceback.print_exc(file=sys.stderr)
            refuse(f"{what} failed: {type(error).__name__}: {error}. The console carries on.", client)

    return run
