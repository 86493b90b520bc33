"""`cdm-console`: serve the console (default), run experiments headless, list parameters, benchmark.

Sub-commands from other packages (`sessions`, `calibrate`) register themselves through their
own `register(subparsers)`; every handler returns an exit code, and errors are one clear line.
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import socket
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NoReturn

from cdm_console import __version__
from cdm_console.params import ParamError, parse_assignments
from cdm_console.registry import check_plugins, get_kit, robot_choices
from cdm_console.resources import SESSIONS_HELP
from cdm_console.sessions.leftovers import clean_leftovers
from cdm_console.sim.numba_cache import cold_cache_note
from cdm_console.sim.runner import run_to_end

#: Environment variable that lets an unexpected error show its traceback (for bug reports).
DEBUG_ENV = "CDM_CONSOLE_DEBUG"
#: Modules that add a sub-command through `register(subparsers)`.
PLUGIN_COMMANDS = (
    "cdm_console.sessions.cli",
    "cdm_console.calibration.cli",
    "cdm_console.claims.cli",
    "cdm_console.studies.cli",
)
TOKEN_ENV, OBSERVER_TOKEN_ENV = "CDM_CONSOLE_TOKEN", "CDM_CONSOLE_OBSERVER_TOKEN"
"""Environment variables `serve` takes its tokens from when --token / --observer-token are not given."""


class _Parser(argparse.ArgumentParser):
    """argparse, but a refused argument is one line (the usage block is what --help prints)."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser (its sub-command parsers are `_Parser`s too)."""
    parser = _Parser(prog="cdm-console", description=__doc__, epilog=SESSIONS_HELP + ".")
    parser.add_argument("--version", action="version", version=f"cdm-console {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    serve = sub.add_parser("serve", help="start the browser console (default)")
    _add_serve_args(serve)
    serve.set_defaults(func=cmd_serve)

    run = sub.add_parser("run", help="run an experiment headless and print its metrics")
    run.add_argument("--robot", default="lims_elbow", choices=robot_choices())
    run.add_argument("--robot-file", type=Path, help="use this robot.yaml instead of the shipped one")
    run.add_argument("--experiment", default=None, help="experiment name, or 'all' (with --table)")
    run.add_argument("--controller", default=None)
    run.add_argument("--calibration", default="none", help="none (default) | oracle | latest | <id>")
    run.add_argument("--set", dest="assignments", action="append", default=[], metavar="NAME=VALUE",
                     help="parameter value in its declared unit (repeatable)")
    run.add_argument("--json", action="store_true", help="print one JSON object")
    run.add_argument("--table", action="store_true", help="with --experiment all: the paper's tables side by side")
    run.add_argument("--save", metavar="NAME", help="record the run as session NAME")
    run.add_argument("--force", action="store_true", help="with --save: overwrite an existing session")
    run.set_defaults(func=cmd_run)

    params = sub.add_parser("params", help="list every declared parameter of a run")
    params.add_argument("--robot", default="lims_elbow", choices=robot_choices())
    params.add_argument("--robot-file", type=Path, help="use this robot.yaml instead of the shipped one")
    params.add_argument("--controller", default=None)
    params.add_argument("--experiment", default=None)
    params.add_argument("--json", action="store_true")
    params.set_defaults(func=cmd_params)

    bench = sub.add_parser("bench", help="real-time factor of each experiment, a reference and whole processes")
    bench.add_argument("--robot", action="append", choices=robot_choices(), help="robot(s) to time (default: all)")
    bench.add_argument("--all-controllers", action="store_true",
                       help="time every controller of each experiment, not only the robot's default one")
    bench.add_argument("--loops-only", action="store_true",
                       help="only the experiments' loops (no yardstick, no whole-process runs)")
    bench.add_argument("--study", action="store_true",
                       help="runs/s of a 100-run LIMS Exp 1 study grid on 1 and 2 Dask workers instead")
    bench.add_argument("--console", action="store_true",
                       help="the console server's CPU and update rates with one headless Chromium tab instead")
    bench.add_argument("--seconds", type=float, default=20.0, help="with --console: seconds measured (default 20)")
    bench.set_defaults(func=cmd_bench)

    for module in PLUGIN_COMMANDS:
        importlib.import_module(module).register(sub)
    return parser


def _add_serve_args(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--robot", default="lims_elbow", choices=robot_choices())
    parser.add_argument("--robot-file", type=Path, help="use this robot.yaml instead of the shipped one")
    parser.add_argument("--host", default="127.0.0.1", type=_host, help="address to bind (default: loopback only)")
    parser.add_argument("--port", type=_port, default=8080, help="TCP port (default 8080; 0: any free port)")
    parser.add_argument("--experiment", default=None)
    parser.add_argument("--controller", default=None)
    parser.add_argument("--token", default=os.environ.get(TOKEN_ENV) or None,
                        help=f"operator token (default ${TOKEN_ENV}, or random); required off loopback")
    parser.add_argument("--observer-token", default=os.environ.get(OBSERVER_TOKEN_ENV) or None,
                        help=f"observer token, view only (default ${OBSERVER_TOKEN_ENV}, or random)")
    parser.add_argument("--require-token", action="store_true", help="require the tokens on loopback too")
    parser.add_argument("--allow-origin", action="append", default=[], metavar="ORIGIN",
                        help="another web origin allowed to connect (e.g. https://proxy.lab:443; repeatable)")
    parser.add_argument("--single-operator", action="store_true",
                        help="one operator tab steers at a time; the others watch until it hands over")


def _port(text: str) -> int:
    """A TCP port for --port (refused here: a bad one would only fail in the server's thread)."""
    try:
        port = int(text, 10)
    except ValueError:
        port = -1
    if not 0 <= port <= 65535:
        raise argparse.ArgumentTypeError(f"expected a port number from 0 to 65535, got {text!r}")
    return port


def _host(text: str) -> str:
    """An address --host can bind: one this machine resolves (an unknown one would leave serve waiting)."""
    try:
        socket.getaddrinfo(text, None, proto=socket.IPPROTO_TCP)
    except (OSError, UnicodeError):
        raise argparse.ArgumentTypeError(f"expected an address or host name this machine resolves, got {text!r}") \
            from None
    return text


def cmd_serve(args: argparse.Namespace) -> int:
    """Start the console and block."""
    from cdm_console.console.access import AccessControl
    from cdm_console.console.app import serve

    kit = _kit(args)  # a broken --robot-file is refused here, before a server starts
    access = AccessControl(args.host, token=args.token, observer_token=args.observer_token,
                           require_token=args.require_token, allowed_origins=args.allow_origin,
                           single_operator=args.single_operator)
    serve(args.robot, host=args.host, port=args.port, experiment=args.experiment, controller=args.controller,
          access=access, kit_loader=lambda name: kit if name == kit.name else get_kit(name))
    return 0


def cmd_run(args: argparse.Namespace) -> int:
    """Run one experiment (or all, as tables) headless."""
    _check_run_flags(args)
    kit = _kit(args)
    if args.experiment == "all":
        from cdm_console.tables import print_tables

        return print_tables(kit, calibration=args.calibration, as_json=args.json)
    experiment = args.experiment or kit.default_experiment
    controller = args.controller or kit.default_controller
    overrides = parse_assignments(args.assignments)
    sim = kit.build(experiment, controller, overrides=overrides, calibration=args.calibration)
    writer = None
    if args.save is not None:
        from cdm_console.sessions.writer import SessionWriter

        writer = SessionWriter.open(sim, args.save, force=args.force)
    wall = run_to_end(sim, on_tick=writer.update if writer else None)
    note = cold_cache_note()
    if note:
        print(note, file=sys.stderr)
    if writer is not None:
        writer.close(complete=True, ended_by="end" if sim.health.ok else "diverged")
        if writer.discarded:
            kept = "; the session saved before under that name is kept" if writer.path.exists() else ""
            print(f"cdm-console: session {args.save!r} discarded: the run recorded no rows{kept}", file=sys.stderr)
    result = {
        "robot": sim.robot,
        "experiment": experiment,
        "controller": controller,
        "calibration": sim.metadata()["calibration"],
        "params": sim.params.as_dict(),
        "sim_seconds": round(sim.t, 6),
        "wall_seconds": round(wall, 3),
        "metrics": sim.metrics(),
    }
    if not sim.health.ok:
        result["health"] = sim.health.reason
    if args.json:
        print(json.dumps(result))
    else:
        print(f"{sim.robot} / {experiment} / {controller} / calibration {result['calibration']}: "
              f"{result['sim_seconds']:g} s simulated in {wall:.2f} s ({sim.t / max(wall, 1e-9):.1f}x real time)")
        for name, value in result["metrics"].items():
            print(f"  {name:28s} {_fmt(value)}")
        if not sim.health.ok:
            print(f"  STOPPED: {sim.health.reason}")
    return 0 if sim.health.ok else 3


def _check_run_flags(args: argparse.Namespace) -> None:
    """Refuse flags that `run` would otherwise ignore without a word."""
    every = args.experiment == "all"
    for flag, used, wrong in (("--save", args.save is not None, every), ("--table", args.table, not every),
                              ("--force", args.force, args.save is None), ("--set", bool(args.assignments), every),
                              ("--controller", args.controller is not None, every)):
        if used and wrong:
            needs = {"--save": "one experiment (not --experiment all)", "--table": "--experiment all",
                     "--force": "--save NAME", "--set": "one experiment (the tables run the paper's values)",
                     "--controller": "one experiment (the tables run every controller)"}[flag]
            raise ValueError(f"{flag} goes with {needs}")


def _kit(args: argparse.Namespace) -> Any:
    """The robot kit, reading `--robot-file` instead of the shipped robot.yaml when given."""
    kit = get_kit(args.robot)
    if args.robot_file is None:
        return kit
    if not hasattr(kit, "with_robot_file"):
        raise ValueError(f"--robot-file is not supported for {args.robot}")
    return kit.with_robot_file(args.robot_file)


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, list):
        return "[" + ", ".join(_fmt(v) for v in value) + "]"
    return str(value)


def cmd_params(args: argparse.Namespace) -> int:
    """List every declared parameter: name, unit, default, range, description."""
    kit = _kit(args)
    controller = args.controller or kit.default_controller
    experiment = args.experiment or kit.default_experiment
    declared = kit.declared_params(experiment, controller)
    if args.json:
        print(json.dumps([p.describe() for p in declared]))
        return 0
    print(f"{kit.name} / controller {controller} / experiment {experiment}: {len(declared)} parameters")
    group = None
    for p in sorted(declared, key=lambda p: p.group):
        if p.group != group:
            group = p.group
            print(f"\n[{group}]")
        print(f"  {p.name:22s} {p.unit or '-':10s} default {p.default!s:12s} {p.range_text():28s} {p.description}")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    """Time every experiment, the LIMS yardstick and whole processes (see `cdm_console.bench.command`),
    or with --study the runs/s of a study grid on 1 and 2 Dask workers."""
    if args.study:
        from cdm_console.studies.bench import bench_study

        bench_study()
        return 0
    if args.console:
        from cdm_console.bench.console import bench_console

        return bench_console(args.seconds)
    from cdm_console.bench.command import cmd_bench as bench

    return bench(args)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the `cdm-console` script."""
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    if not argv or (argv[0].startswith("-") and argv[0] not in ("-h", "--help", "--version")):
        argv = ["serve", *argv]
    args = parser.parse_args(argv)
    try:
        # a headless run loads only its robot's plug-ins (studies start thousands); other commands check them all
        for problem in check_plugins(args.robot if args.func is cmd_run else None):
            print(f"cdm-console: {problem}", file=sys.stderr)
        note = clean_leftovers()
        if note:
            print(f"cdm-console: {note}", file=sys.stderr)
        return args.func(args)
    except (ParamError, ValueError, FileExistsError, FileNotFoundError) as exc:  # RobotFileError is a ValueError
        print(f"cdm-console: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # a Ctrl-C that no command handled (e.g. during start-up): one line, not a traceback
        print("cdm-console: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader left (`| head`): stop quietly, as a shell tool does
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # the exit's flush must not meet the pipe
        return 141
    except Exception as exc:  # a bug, not a refusal: still one line, the traceback on request
        if os.environ.get(DEBUG_ENV):
            raise
        text = " ".join(str(exc).split())[:300]
        print(f"cdm-console: internal error ({type(exc).__name__}: {text}); set {DEBUG_ENV}=1 for the traceback",
              file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
