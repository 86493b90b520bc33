"""Where sessions live on disk and which names they may have.

A session is a folder `<root>/<name>/` holding `session.yaml`. The root is `CDM_CONSOLE_SESSIONS` if set,
else the source checkout's `sessions/` folder, else the user's data directory. Names are
validated here, once, so that no command can escape the root or overwrite a session by accident.
"""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

from cdm_console.resources import DEFAULT_SESSIONS_DIR

#: Environment variable that overrides the default sessions root.
ROOT_ENV = "CDM_CONSOLE_SESSIONS"
#: Default root: the checkout's `sessions/` folder, else the user's data directory (see `resources`).
DEFAULT_ROOT = DEFAULT_SESSIONS_DIR
#: File whose presence makes a folder a session.
META_FILE = "session.yaml"
#: Names under the root that belong to other features (calibrations live in sessions/calibrations/).
RESERVED_NAMES = frozenset({"calibrations", "studies"})

#: Hidden folders beside a session being overwritten: `.<name>.new-*` holds the new recording until its
#: first rows are on disk, `.<name>.old-*` the old session for the instant of the swap (see `writer`).
STAGING_MARK, RETIRED_MARK = ".new-", ".old-"

_NAME_RE = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,63}")


def is_safe_name(name: object) -> bool:
    """Whether `name` is 1-64 letters, digits, '.', '_' or '-' from a letter or digit, no '..': the whole
    of it (a full match: a trailing newline or any other character fails)."""
    return isinstance(name, str) and _NAME_RE.fullmatch(name) is not None and ".." not in name


class SessionError(ValueError):
    """A session name, folder or file was refused; the message says which and why."""


def sessions_root(root: str | Path | None = None) -> Path:
    """The folder sessions are stored in: `root` if given, else $CDM_CONSOLE_SESSIONS, else sessions/."""
    if root is not None:
        return Path(root)
    env = os.environ.get(ROOT_ENV)
    return Path(env) if env else DEFAULT_ROOT


def validate_name(name: str, what: str = "session") -> str:
    """Return `name` if it is a safe session (or study) name, else raise `SessionError` saying what is allowed."""
    if not is_safe_name(name):
        raise SessionError(
            f"invalid {what} name {name!r}: use 1-64 letters, digits, '.', '_' or '-', "
            "starting with a letter or digit (no '/', no '..')"
        )
    if name in RESERVED_NAMES:
        raise SessionError(f"invalid {what} name {name!r}: reserved for {name} storage")
    return name


def session_dir(name: str, root: str | Path | None = None) -> Path:
    """The folder of session `name` (validated), whether or not it exists."""
    return sessions_root(root) / validate_name(name)


def existing_session_dir(name: str, root: str | Path | None = None) -> Path:
    """The folder of an existing session, or `SessionError` naming the missing session."""
    path = session_dir(name, root)
    if not (path / META_FILE).is_file():
        raise SessionError(f"no session named {name!r} in {sessions_root(root)}")
    return path


def session_names(root: str | Path | None = None) -> list[str]:
    """Names of every stored session, sorted."""
    base = sessions_root(root)
    if not base.is_dir():
        return []
    return sorted(p.name for p in base.iterdir()
                  if is_safe_name(p.name) and p.name not in RESERVED_NAMES and (p / META_FILE).is_file())


def remove_session(name: str, root: str | Path | None = None) -> Path:
    """Delete a stored session's folder; returns the path removed."""
    path = existing_session_dir(name, root)
    shutil.rmtree(path)
    return path
