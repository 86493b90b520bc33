"""`cdm-console calibrate`: run a procedure headless, or list, show, compare, activate and roll back calibrations.

    cdm-console calibrate --robot lims_elbow --procedure fkin --known-load-kg 0.7 [--set NAME=VALUE ...] [--json]
    cdm-console calibrate --robot lims_elbow --procedure zero-offset [--base latest|ID] [--set ...] [--json]
    cdm-console calibrate list | show ID | compare [A [B]] | activate ID | rollback   [--robot R] [--json]

`--set` takes the procedures' own parameters (sweep_time_s, smoothing_deg, hold_tau_m, ...) and
the rig's (true_fkin_scale, joint_encoder_bits, K1, ...). Exit codes: 0 done, 1 the procedure
failed or did not converge (nothing saved), 2 a refused argument.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Callable
from typing import Any

#: Robots with calibration procedures.
CALIBRATED_ROBOTS = ("lims_elbow",)

#: Where the handlers live: imported only when a calibrate command runs (they load scipy and the plant).
COMMANDS_MODULE = "cdm_console.calibration.commands"

Handler = Callable[[argparse.Namespace], int]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add `calibrate` and its commands to the `cdm-console` argument parser."""
    parser = subparsers.add_parser("calibrate", help="run the f_kin or zero-offset calibration; manage calibrations",
                                   description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    _robot_option(parser, argparse.SUPPRESS)
    parser.add_argument("--procedure", choices=("fkin", "zero-offset"), help="run this procedure")
    parser.add_argument("--known-load-kg", type=float, help="fkin: mass of the known load (kg)")
    parser.add_argument("--base", default="latest", help="zero-offset: the calibration to correct (default latest)")
    parser.add_argument("--set", dest="assignments", action="append", default=[], metavar="NAME=VALUE",
                        help="procedure or rig parameter in its declared unit (repeatable)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.set_defaults(func=_guarded("cmd_procedure"))
    commands = parser.add_subparsers(dest="calibration_command", metavar="COMMAND")
    for name, handler, text in (("list", "cmd_list", "every saved calibration, the active one marked"),
                                ("rollback", "cmd_rollback", "re-activate the previously active calibration")):
        sub = commands.add_parser(name, help=text)
        _common(sub).set_defaults(func=_guarded(handler))
    show = _common(commands.add_parser("show", help="one calibration's summary"))
    show.add_argument("id")
    show.set_defaults(func=_guarded("cmd_show"))
    comp = _common(commands.add_parser("compare", help="two calibrations (default: the active one and its parent "
                                                       "or predecessor)"))
    comp.add_argument("ids", nargs="*", metavar="ID")
    comp.set_defaults(func=_guarded("cmd_compare"))
    activate = _common(commands.add_parser("activate", help="make a saved calibration the active one"))
    activate.add_argument("id")
    activate.set_defaults(func=_guarded("cmd_activate"))


def _robot_option(parser: argparse.ArgumentParser, default: Any) -> None:
    parser.add_argument("--robot", default=default, choices=CALIBRATED_ROBOTS)


def _common(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    _robot_option(parser, argparse.SUPPRESS)
    parser.add_argument("--json", action="store_true", default=argparse.SUPPRESS, help="print JSON")
    return parser


def _guarded(handler_name: str) -> Handler:
    """The handler `handler_name` of the commands module, imported when it runs; a refusal becomes one
    line on stderr and exit code 2."""

    def run(args: argparse.Namespace) -> int:
        from cdm_console.calibration.fkin_fit import CalibrationError
        from cdm_console.model.robot_file import RobotFileError
        from cdm_console.params import ParamError

        args.robot = getattr(args, "robot", CALIBRATED_ROBOTS[0])
        args.json = getattr(args, "json", False)
        try:
            return getattr(importlib.import_module(COMMANDS_MODULE), handler_name)(args)
        except (CalibrationError, ParamError, RobotFileError) as error:
            print(f"cdm-console calibrate: error: {error}", file=sys.stderr)
            return 2

    return run
