"""Where the package finds its data: the shipped robots, the static files and the default sessions folder.

In a built wheel `robots/` and `static/` are package data inside `cdm_console/` (setup.py maps the
repository's top-level folders there); in a source checkout they are read where they are.
Sessions go to $CDM_CONSOLE_SESSIONS, else the checkout's `sessions/`, else the user's data directory.
"""

from __future__ import annotations

from pathlib import Path

import platformdirs

PACKAGE_DIR = Path(__file__).resolve().parent


def _source_root() -> Path | None:
    """The repository this package runs from, if it runs from a source checkout (editable install)."""
    root = PACKAGE_DIR.parent
    return root if (root / "pyproject.toml").is_file() and (root / "robots").is_dir() else None


SOURCE_ROOT = _source_root()


def _data_dir(name: str) -> Path:
    inside = PACKAGE_DIR / name
    return inside if inside.is_dir() or SOURCE_ROOT is None else SOURCE_ROOT / name


#: Folder holding one sub-folder per shipped robot (URDF + robot.yaml).
ROBOTS_DIR = _data_dir("robots")
#: The console's static files (report template, screenshots).
STATIC_DIR = _data_dir("static")
#: Sessions folder when $CDM_CONSOLE_SESSIONS is not set.
DEFAULT_SESSIONS_DIR = (SOURCE_ROOT / "sessions" if SOURCE_ROOT is not None
                        else Path(platformdirs.user_data_dir("cdm-console")) / "sessions")
#: Says where sessions go, for --help.
SESSIONS_HELP = ("sessions are stored in $CDM_CONSOLE_SESSIONS if set, else in the source checkout's sessions/ "
                 f"folder, else in the user's data directory (here: {DEFAULT_SESSIONS_DIR})")
