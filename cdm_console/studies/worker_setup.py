"""Set-up of a LocalCluster's worker processes (a Dask preload): Ctrl-C is the study command's to handle.

A terminal's Ctrl-C reaches every process of its foreground group. The command (or the console)
stops the study and closes its cluster itself, so each worker ignores SIGINT instead of printing a
KeyboardInterrupt traceback of its own.
"""

from __future__ import annotations

import signal
from typing import Any


def dask_setup(worker: Any) -> None:
    """Called by Dask in the worker process as it starts."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
