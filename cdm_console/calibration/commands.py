"""The handlers of `cdm-console calibrate` (the parser is `calibration.cli`, which imports this lazily)."""

from __future__ import annotations

import argparse
import json
import time
from typing import Any

from cdm_console.calibration import store
from cdm_console.calibration.compare import compare
from cdm_console.calibration.fkin_fit import CalibrationError
from cdm_console.calibration.fkin_procedure import FkinCalibration
from cdm_console.calibration.params import FKIN_PARAMS, ZERO_OFFSET_PARAMS
from cdm_console.calibration.rig import Rig
from cdm_console.calibration.runner import run_to_end
from cdm_console.calibration.zero_offset_procedure import ZeroOffsetCalibration
from cdm_console.kits.lims_elbow import KIT
from cdm_console.model.lims.cables import ideal_fkin
from cdm_console.params import ParamSet, parse_assignments


def split_assignments(assignments: list[str]) -> tuple[dict[str, str], dict[str, str]]:
    """(procedure values, rig values) from `--set NAME=VALUE` strings."""
    procedure_names = {p.name for p in (*FKIN_PARAMS, *ZERO_OFFSET_PARAMS)}
    values = parse_assignments(assignments)
    own = {k: v for k, v in values.items() if k in procedure_names}
    return own, {k: v for k, v in values.items() if k not in procedure_names}


def cmd_procedure(args: argparse.Namespace) -> int:
    """Run one procedure to its end with scripted operator actions."""
    if args.procedure is None:
        raise CalibrationError("give --procedure fkin|zero-offset, or a command (list, show, compare, activate, "
                               "rollback)")
    own, rig_values = split_assignments(args.assignments)
    rig = Rig(KIT, rig_values)
    if args.procedure == "fkin":
        params = ParamSet.of(FKIN_PARAMS, own)
        if args.known_load_kg is not None:
            params.set("known_load_kg", args.known_load_kg)
        procedure: FkinCalibration | ZeroOffsetCalibration = FkinCalibration(rig, params)
    else:
        procedure = ZeroOffsetCalibration(rig, args.base, ParamSet.of(ZERO_OFFSET_PARAMS, own))
    log = None if args.json else (lambda view: print(f"[{view.index + 1}/{view.count}] {view.title}", flush=True))
    start = time.perf_counter()
    error = ""
    try:
        run_to_end(procedure, log)
    except CalibrationError as failure:
        error = str(failure)
    result = _summary(procedure, error, time.perf_counter() - start)
    if args.json:
        print(json.dumps(result))
    else:
        _print_summary(result)
    return 1 if error else 0


def _summary(procedure: FkinCalibration | ZeroOffsetCalibration, error: str, wall_s: float) -> dict[str, Any]:
    zero = isinstance(procedure, ZeroOffsetCalibration)
    fitted = zero or procedure.fit is not None
    truth: dict[str, Any] = procedure.truth() if fitted else {}
    return {
        "robot": procedure.robot,
        "procedure": procedure.name,
        "id": procedure.result.get("id"),
        "fkin_max_error_mm": truth.get("fkin_max_error_mm"),
        "ideal_max_error_mm": truth.get("ideal_max_error_mm"),
        "improvement": truth.get("improvement"),
        "truth_label": truth.get("label"),
        "rounds": len(procedure.rounds) if zero else 0,
        "converged": procedure.converged if zero else None,
        "offset_mm": procedure.result.get("offset_mm"),
        "round_log": procedure.rounds if zero else [],
        "error": error or None,
        "wall_seconds": round(wall_s, 3),
    }


def _print_summary(result: dict[str, Any]) -> None:
    for entry in result["round_log"]:
        print(f"  round {entry['round']}: offset {entry['offset_mm']:+.4f} mm, "
              f"|u| {entry['u_abs_push_positive_nm']:.4f} / {entry['u_abs_push_negative_nm']:.4f} N·m, "
              f"D = {entry['imbalance_nm']:+.5f} N·m"
              f"{' (converged)' if entry['converged'] else ''}")
    if result["error"]:
        print(f"FAILED: {result['error']}")
    else:
        print(f"saved {result['id']} (active); offset {result['offset_mm']:+.4f} mm")
    if result["fkin_max_error_mm"] is not None:
        print(f"  {result['truth_label']}: calibrated {result['fkin_max_error_mm']:.4f} mm, "
              f"ideal {result['ideal_max_error_mm']:.4f} mm ({result['improvement']:.1f}x better)")


def cmd_list(args: argparse.Namespace) -> int:
    """Every saved calibration, oldest first."""
    active = store.active_id(args.robot)
    never = store.never_activated(args.robot)
    rows = [{"id": c.id, "active": c.id == active, "never_activated": c.id in never,
             "procedure": c.summary.get("procedure"),
             "parent": c.summary.get("parent"), "created_utc": c.summary.get("created_utc"),
             "offset_mm": c.summary.get("offset_mm"),
             "fkin_max_error_mm": (c.summary.get("simulation_truth") or {}).get("fkin_max_error_mm")}
            for c in store.list_calibrations(args.robot)]
    if args.json:
        print(json.dumps(rows))
        return 0
    if not rows:
        print(f"no calibrations for {args.robot} in {store.robot_dir(args.robot)}")
    for row in rows:
        print(f"{'*' if row['active'] else ' '} {row['id']:34s} {row['procedure']:12s} "
              f"offset {row['offset_mm']:+.4f} mm  sim-truth error {row['fkin_max_error_mm']} mm  "
              f"parent {row['parent']}{'  (saved, never activated)' if row['never_activated'] else ''}")
    for calibration_id in never:
        print(f"note: {calibration_id} was saved but never activated (the save was interrupted); "
              f"`cdm-console calibrate activate {calibration_id}` makes controllers use it")
    return 0


def cmd_show(args: argparse.Namespace) -> int:
    """One calibration's YAML summary."""
    summary = store.load(args.robot, args.id).summary
    print(json.dumps(summary, indent=None if args.json else 2))
    return 0


def cmd_compare(args: argparse.Namespace) -> int:
    """Compare two calibrations (by default the active one with its parent, else its predecessor)."""
    ids = list(args.ids)
    if len(ids) > 2:
        raise CalibrationError("compare takes at most two ids")
    if not ids:
        ids = [store.resolve(args.robot, "latest").id]
    if len(ids) == 1:
        ids.append(previous_of(args.robot, ids[0]))
    d = KIT.description
    result = compare(store.load(args.robot, ids[0]), store.load(args.robot, ids[1]),
                     ideal_fkin(d.n_segments, d.d_m, d.rho_m))
    if args.json:
        print(json.dumps(result))
    else:
        offsets = result["offset_mm"]
        print(f"{result['a']} vs {result['b']}: offsets {offsets[0]:+.4f} / {offsets[1]:+.4f} mm; f_kin differs by "
              f"up to {result['max_difference_mm']:.4f} mm (cable length) at {result['at_deg']:g} deg,"
              f" {result['mean_difference_mm']:+.4f} mm on average over {result['common_range_deg']} deg")
    return 0


def previous_of(robot: str, calibration_id: str) -> str:
    """The calibration a new one is compared with: its parent, else the one saved just before it."""
    parent = store.load(robot, calibration_id).summary.get("parent")
    if parent:
        return parent
    ids = [c.id for c in store.list_calibrations(robot)]
    index = ids.index(calibration_id)
    if index == 0:
        raise CalibrationError(f"{calibration_id} has no parent and no predecessor to compare with")
    return ids[index - 1]


def cmd_activate(args: argparse.Namespace) -> int:
    """Make a calibration the active one."""
    store.set_active(args.robot, args.id)
    print(f"active calibration for {args.robot}: {args.id}")
    return 0


def cmd_rollback(args: argparse.Namespace) -> int:
    """Go back to the previously active calibration."""
    print(f"rolled back; active calibration for {args.robot}: {store.rollback(args.robot)}")
    return 0
