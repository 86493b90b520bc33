"""Whether a value a client sends for a widget is one the shared GUI can hold and send to every tab.

viser casts a client's value to the widget's current type and keeps it for every tab, including
tabs that join later: an int beyond 64 bits then breaks msgpack for each new tab, NaN reaches the
callbacks, and a dict becomes a string. The browser only ever sends a value of the widget's own
type, so anything else is garbage and is dropped before viser sees it.
"""

from __future__ import annotations

import math
from typing import Any

MAX_TEXT = 10_000
"""Longest text a client may put in a text widget (characters)."""
MAX_INT = 2**53
"""Largest integer magnitude a client may send (exact in a JavaScript number and in a float)."""


def value_fits(current: Any, value: Any) -> bool:
    """Whether `value` may replace a widget value `current`: same kind, finite, bounded."""
    if isinstance(current, bool):
        return isinstance(value, bool)
    if isinstance(current, int | float):
        return _number(value, integral=isinstance(current, int))
    if isinstance(current, str):
        return isinstance(value, str) and len(value) <= MAX_TEXT
    if isinstance(current, tuple):
        return (isinstance(value, list | tuple) and len(value) == len(current)
                and all(value_fits(c, v) for c, v in zip(current, value, strict=True)))
    return False


def _number(value: Any, *, integral: bool) -> bool:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return False
    if not math.isfinite(value) or abs(value) > MAX_INT:
        return False
    return not integral or float(value).is_integer()
