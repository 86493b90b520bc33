"""`cdm-console sessions ...`: list, show, export, compare, remove and report recorded sessions.

`register(subparsers)` adds the sub-command; every handler returns an exit code, and every
refusal (unknown or invalid name, bad time window, unwritable output) is one line on stderr
with exit code 2.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from cdm_console.sessions.exporters import EXPORTERS, export
from cdm_console.sessions.store import SessionError, remove_session, sessions_root

if TYPE_CHECKING:  # numpy and the session reader load with a command that reads a session, not with --help
    from cdm_console.sessions.session import Session


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add `sessions` and its commands to the `cdm-console` argument parser."""
    parser = subparsers.add_parser(
        "sessions",
        help="list, show, export, compare, remove and report recorded sessions",
        description=f"Recorded sessions live in {sessions_root()} (set $CDM_CONSOLE_SESSIONS to change).",
    )
    commands = parser.add_subparsers(dest="sessions_command", required=True, metavar="COMMAND")
    commands.add_parser("list", help="every stored session").set_defaults(func=_guarded(cmd_list))
    show = commands.add_parser("show", help="one session's setup, parameters, changes and metrics")
    show.add_argument("name")
    show.set_defaults(func=_guarded(cmd_show))
    export = commands.add_parser("export", help="write a session as CSV or MCAP")
    export.add_argument("name")
    export.add_argument("--format", required=True, choices=sorted(EXPORTERS))
    export.add_argument("--out", required=True, type=Path, help="file to write")
    export.add_argument("--from", dest="t_from", type=_seconds, metavar="S", help="first sim time to include (s)")
    export.add_argument("--to", dest="t_to", type=_seconds, metavar="S", help="last sim time to include (s)")
    export.set_defaults(func=_guarded(cmd_export))
    comp = commands.add_parser("compare", help="setup, metrics and signal differences of two sessions")
    comp.add_argument("a")
    comp.add_argument("b")
    comp.set_defaults(func=_guarded(cmd_compare))
    rm = commands.add_parser("rm", help="delete a session")
    rm.add_argument("name")
    rm.set_defaults(func=_guarded(cmd_rm))
    report = commands.add_parser("report", help="HTML report with paper-style plots and the metrics table")
    report.add_argument("names", nargs="+", metavar="NAME")
    report.add_argument("--out", required=True, type=Path, help="folder to write index.html and figures into")
    report.set_defaults(func=_guarded(cmd_report))


Handler = Callable[[argparse.Namespace], int]


def _guarded(handler: Handler) -> Handler:
    """Turn a refusal raised by `handler` into one line on stderr and exit code 2."""

    def run(args: argparse.Namespace) -> int:
        try:
            return handler(args)
        except (SessionError, ValueError, OSError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2

    run.__doc__ = handler.__doc__
    return run


def _seconds(text: str) -> float:
    """A finite sim time for --from / --to."""
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number of seconds, got {text!r}")
    return value


def _status(session: Session) -> str:
    return "complete" if session.complete else "INCOMPLETE"


def cmd_list(args: argparse.Namespace) -> int:
    """Print one line per stored session."""
    from cdm_console.sessions.session import list_sessions

    unreadable: dict[str, str] = {}
    sessions = list_sessions(unreadable=unreadable)
    for name, reason in unreadable.items():
        print(f"cdm-console: session {name!r} is unreadable: {reason}", file=sys.stderr)
    if not sessions:
        print(f"no sessions in {sessions_root()}")
        return 0
    width = max(len(s.name) for s in sessions)
    print(f"{'NAME':{width}}  {'STATUS':10}  {'ROBOT':12}  {'EXPERIMENT':10}  {'CONTROLLER':12}  {'SIM S':>8}  CREATED")
    for s in sessions:
        m = s.meta
        print(
            f"{s.name:{width}}  {_status(s):10}  {m.get('robot', '?'):12}  {m.get('experiment', '?'):10}  "
            f"{m.get('controller', '?'):12}  {s.duration_s:8.3f}  {m.get('created_utc', '?')}"
        )
    return 0


def cmd_show(args: argparse.Namespace) -> int:
    """Print one session's setup, columns, parameters, live changes and metrics."""
    from cdm_console.sessions.session import change_line, load_session

    s = load_session(args.name)
    m = s.meta
    print(f"session {s.name} ({_status(s)}{', ended by ' + m['ended_by'] if m.get('ended_by') else ''})")
    for key in ("robot", "experiment", "controller", "calibration", "seed", "package_version", "created_utc"):
        print(f"  {key}: {m.get(key)}")
    start = f"{s.t[0]:.3f}" if len(s.t) else "-"
    print(f"  rows: {len(s.t)} at {1 / m['control_dt']:g} Hz from sim t = {start} s, {s.duration_s:.3f} s long")
    print(f"  frames: {len(s.frames)}; folder: {s.path}")
    for warning in s.warnings:
        print(f"  warning: {warning}")
    print("columns:")
    for column in s.data_columns():
        print(f"  {column} [{s.unit(column)}]")
    print("parameters at start:")
    for name, value in s.params.items():
        print(f"  {name} = {value}")
    print(f"live changes: {len(s.param_changes) or 'none'}")
    for c in s.param_changes:
        print(f"  {change_line(c)}")
    print("metrics:" if m.get("metrics") else "metrics: none (the session was not closed)")
    for name, value in (m.get("metrics") or {}).items():
        print(f"  {name}: {value}")
    return 0


def cmd_export(args: argparse.Namespace) -> int:
    """Write the session (or the window --from..--to) as CSV or MCAP."""
    if args.t_from is not None and args.t_to is not None and args.t_from > args.t_to:
        raise ValueError(f"--from {args.t_from:g} is after --to {args.t_to:g}")
    from cdm_console.sessions.session import load_session

    session = load_session(args.name)
    count = export(session, args.format, args.out, t_from=args.t_from, t_to=args.t_to)
    what = "rows" if args.format == "csv" else "messages"
    print(f"wrote {args.out} ({count} {what}, {args.out.stat().st_size} bytes)")
    return 0


def cmd_compare(args: argparse.Namespace) -> int:
    """Print how sessions A and B differ."""
    from cdm_console.sessions.compare import compare, format_comparison
    from cdm_console.sessions.session import load_session

    print(format_comparison(compare(load_session(args.a), load_session(args.b))))
    return 0


def cmd_rm(args: argparse.Namespace) -> int:
    """Delete a session."""
    print(f"removed {remove_session(args.name)}")
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    """Write the HTML report of one or more sessions."""
    from cdm_console.sessions.report import write_report  # matplotlib only when reporting
    from cdm_console.sessions.session import load_session

    index = write_report([load_session(n) for n in args.names], args.out)
    print(f"wrote {index}")
    return 0
