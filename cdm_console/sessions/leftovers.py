"""Clean what a killed process leaves under the sessions root, and say so in one line.

Every write there is atomic: a temporary name (`*.tmp` chunks and metadata, hidden `.<id>.*`
calibration staging folders, `.active.*` files, `.<name>.new-*` overwriting recordings that had no
rows yet) renamed into place. A kill between the two leaves the temporary behind; it is never read,
only in the way. A session moved aside for the instant of an overwrite (`.<name>.old-*`) is put back
when the kill left no session under its name, and removed otherwise. Entries younger than
`MIN_AGE_S` are left alone, as another console or command may be writing them right now.
"""

from __future__ import annotations

import shutil
import time
from pathlib import Path

from cdm_console.sessions.store import RETIRED_MARK, STAGING_MARK, sessions_root

#: Temporaries younger than this may belong to a writer still running (a write takes milliseconds).
MIN_AGE_S = 5.0


def leftovers(root: str | Path | None = None) -> list[Path]:
    """Temporaries a killed writer left under the sessions root (older than `MIN_AGE_S`)."""
    base = sessions_root(root)
    if not base.is_dir():
        return []
    found = [*base.glob("*/chunks/*.tmp"), *base.glob("*/*.yaml.tmp"), *base.glob(f".*{STAGING_MARK}*"),
             *base.glob(f".*{RETIRED_MARK}*"), *base.glob("calibrations/*/.*.*"), *base.glob("calibrations/*/*.tmp")]
    cutoff = time.time() - MIN_AGE_S
    return sorted(p for p in found if p.lstat().st_mtime < cutoff)


def _restore_retired(paths: list[Path]) -> int:
    """Put back each session an overwrite moved aside where no session took its name; returns how many."""
    restored = 0
    for path in paths:
        name, mark, _ = path.name[1:].rpartition(RETIRED_MARK)
        target = path.with_name(name)
        if mark and path.is_dir() and not path.is_symlink() and not target.exists():
            path.rename(target)
            restored += 1
    return restored


def clean_leftovers(root: str | Path | None = None) -> str:
    """Remove the leftovers; returns the one-line note to print ('' when there were none)."""
    found = leftovers(root)
    restored = _restore_retired([p for p in found if RETIRED_MARK in p.name and p.parent == sessions_root(root)])
    removed = [p for p in found if p.exists()]
    folders = 0
    for path in removed:
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path, ignore_errors=True)
            folders += 1
        else:
            path.unlink(missing_ok=True)
    if not removed and not restored:
        return ""
    files = len(removed) - folders
    back = f"; put back {restored} session(s) an interrupted overwrite had moved aside" if restored else ""
    return (f"cleaned up after an interrupted run: removed {files} unfinished file(s) and {folders} "
            f"unfinished folder(s) under {sessions_root(root)}{back}")
