"""`cdm-console claims [--robot R] [--json]`: check every claim of the papers on simulated runs.

Prints, per claim, HOLDS or FAILS, the sim's numbers the check read, the paper's number and,
for a claim that fails, the physical reason written in the robot file (`why`).
"""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from cdm_console.registry import KITS, get_kit, robot_choices, robot_names

if TYPE_CHECKING:  # the ledger reads robot files (PyYAML, pydantic): loaded by the handlers, not by --help
    from cdm_console.claims.evaluate import ClaimResult
    from cdm_console.claims.ledger import Claim


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add `claims` to the `cdm-console` argument parser."""
    parser = subparsers.add_parser("claims", help="check the papers' claims (the ledger in each robot file)")
    parser.add_argument("--robot", action="append", choices=robot_choices(), help="robot(s) (default: all)")
    parser.add_argument("--json", action="store_true", help="print one JSON list of results")
    parser.add_argument("--workers", type=int, default=2, help="parallel processes (default 2)")
    parser.add_argument("--write-readme", type=Path, metavar="README",
                        help="also rewrite the claims section of this README (the robots that ship with it)")
    parser.set_defaults(func=cmd_claims)


def shipped_robots() -> list[str]:
    """The robots of this repository (the README's); plug-in robots document their claims themselves."""
    return sorted(KITS)


def robot_claims(robot: str) -> tuple[Claim, ...]:
    """The shipped robot file's claims, checked against the robot's experiments and controllers."""
    return kit_claims(get_kit(robot))


def kit_claims(kit: Any) -> tuple[Claim, ...]:
    """The claims of the robot file a kit reads (none for a kit without a robot file)."""
    path = getattr(kit, "robot_file", None)
    if path is None:
        return ()
    from cdm_console.claims.evaluate import check_against  # the check expressions: only when claims are read
    from cdm_console.claims.ledger import load_claims
    from cdm_console.claims.robot_values import resolve
    from cdm_console.model.robot_file import load_yaml

    claims = load_claims(path)
    check_against(claims, kit, str(path))
    data = load_yaml(path)
    return tuple(with_paper_number(resolve(claim, data, kit, str(path)), kit, str(path)) for claim in claims)


def with_paper_number(claim: Claim, kit: Any, where: str) -> Claim:
    """A claim with a `value` and no `paper` takes the paper's number from the experiment's table (one home)."""
    from cdm_console.claims.ledger import ClaimsError

    if claim.paper is not None or claim.value is None:
        return claim
    ref = claim.value.refs[0]
    number = kit.paper_values(ref.run.experiment, ref.run.controller, ref.run.overrides).get(ref.metric)
    if number is None and "paper" in claim.check.code.co_names:
        raise ClaimsError(f"{where}: claim {claim.id}: check uses 'paper' but neither the claim nor "
                          f"experiments.{ref.run.experiment}.paper gives {ref.metric} for {ref.run.label()}")
    return replace(claim, paper=number)


def check_robot(robot: str, *, workers: int = 2, progress: Any = "print") -> list[ClaimResult]:
    """Every claim of one robot, judged on its runs (each distinct run computed once); `progress`
    is called per finished run ("print": a progress bar on stderr)."""
    from cdm_console.claims.evaluate import judge, needed_runs, print_progress, run_all

    progress = print_progress if progress == "print" else progress
    claims = robot_claims(robot)
    metrics = run_all(robot, needed_runs(claims), workers=workers, progress=progress)
    return [judge(claim, metrics) for claim in claims]


def cmd_claims(args: argparse.Namespace) -> int:
    """Run the ledgers and print them; failing claims are results, not errors (exit 0)."""
    from cdm_console.claims.ledger import ClaimsError

    if args.workers < 1:
        raise ClaimsError(f"--workers: expected at least 1, got {args.workers}")
    output = []
    robots = args.robot or robot_names()
    if args.write_readme:
        if args.robot:
            raise ClaimsError("--write-readme: the README lists every shipped robot's claims; leave out --robot")
        from cdm_console.claims import readme

        try:
            readme.check_target(args.write_readme)
        except ValueError as error:
            raise ClaimsError(f"--write-readme: {error}") from None
        robots = shipped_robots()
    everything = {}
    for robot in robots:
        results = everything[robot] = check_robot(robot, workers=args.workers)
        if args.json:
            output.extend({"robot": robot, **r.as_dict()} for r in results)
            continue
        held = sum(r.holds for r in results)
        print(f"\n{robot}: {held} of {len(results)} claims hold")
        for result in results:
            print(format_result(result))
    if args.json:
        print(json.dumps(output))
    if args.write_readme:
        readme.write(args.write_readme, everything, {robot: get_kit(robot).title for robot in robots})
    return 0


def format_result(result: ClaimResult) -> str:
    """A few lines per claim: verdict, claim and where, the numbers, the paper's, and why it fails."""
    c = result.claim
    lines = [f"  {'HOLDS' if result.holds else 'FAILS'}  {c.id}: {c.claim}  ({c.where})"]
    if result.value is not None or c.paper is not None:
        lines.append(f"         sim {_fmt(result.value)}   paper {_fmt(c.paper)}")
    lines.append(f"         check: {c.check.text}")
    lines.extend(f"           {label} = {_fmt(value)}" for label, value in result.numbers.items())
    if result.problem:
        lines.append(f"         not evaluated: {result.problem}")
    if not result.holds and c.why:
        lines.append(f"         why: {c.why.strip()}")
    return "\n".join(lines)


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    return "-" if value is None else str(value)
