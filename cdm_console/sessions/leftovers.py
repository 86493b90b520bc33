"""Clean what a killed process leaves under the sessions root, and say so in one line.

Every write there is atomic: a temporary name (`*.tmp` chunks and metadata, hidden `.<id>.*`
calibration staging folders, `.active.*` files) renamed into place. A kill between the two leaves
the temporary behind; it is never read, only in the way. Entries younger than `MIN_AGE_S` are left
alone, as another console or command may be writing them right now.
"""

from __future__ import annotations

import shutil
import time
from pathlib import Path

from cdm_console.sessions.store import sessions_root

#: Temporaries younger than this may belong to a writer still running (a write takes milliseconds).
MIN_AGE_S = 5.0


def leftovers(root: str | Path | None = None) -> list[Path]:
    """Temporaries a killed writer left under the sessions root (older than `MIN_AGE_S`)."""
    base = sessions_root(root)
    if not base.is_dir():
        return []
    found = [*base.glob("*/chunks/*.tmp"), *base.glob("*/*.yaml.tmp"),
             *base.glob("calibrations/*/.*.*"), *base.glob("calibrations/*/*.tmp")]
    cutoff = time.time() - MIN_AGE_S
    return sorted(p for p in found if p.lstat().st_mtime < cutoff)


def clean_leftovers(root: str | Path | None = None) -> str:
    """Remove the leftovers; returns the one-line note to print ('' when there were none)."""
    removed = leftovers(root)
    folders = 0
    for path in removed:
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path, ignore_errors=True)
            folders += 1
        else:
            path.unlink(missing_ok=True)
    if not removed:
        return ""
    files = len(removed) - folders
    return (f"cleaned up after an interrupted run: removed {files} unfinished file(s) and {folders} "
            f"unfinished calibration folder(s) under {sessions_root(root)}")
