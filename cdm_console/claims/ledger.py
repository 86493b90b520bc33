"""The claims of a robot file (its `claims:` list), loaded and validated.

Each claim is a mapping::

    - id: exp1.order          # unique within the file
      claim: "proposed < PID < kinematics in MAE at every load"   # the claim in a few words
      where: "Sec. IV, Experiment 1, Table I"                     # where the paper makes it
      check: "exp1[load_kg=0.7].proposed.mae_deg < exp1[load_kg=0.7].pid.mae_deg"
      value: "exp1[load_kg=0.7].proposed.mae_deg"   # optional: the sim's number shown for the claim
      paper: 0.012                                  # optional: the paper's number beside it (default:
                                                    # the experiment's `paper` table for the value's run)
      why: "..."                                    # required where the claim is known to fail

`check` is an expression over run metrics (see `cdm_console.claims.expression`); where the claim
has `value` and `paper`, the check may use those two names. The runs a claim needs (its variants)
are the ones its check and value name. Errors name the file, the field and what was expected.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cdm_console.claims.expression import Check, ExpressionError, MetricRef, RunRef, parse_check
from cdm_console.model.robot_file import RobotFileError, load_yaml

REQUIRED = ("id", "claim", "where", "check")
OPTIONAL = ("value", "paper", "why")


class ClaimsError(ValueError):
    """A claims list was refused; the message names the file, the field and what was expected."""


@dataclass(frozen=True)
class Claim:
    """One claim of a paper and how the simulation checks it."""

    id: str
    claim: str
    where: str
    check: Check
    value: Check | None = None
    paper: float | str | None = None
    why: str | None = None

    @property
    def refs(self) -> tuple[MetricRef, ...]:
        """Every metric the claim reads (check first, then value)."""
        extra = () if self.value is None else tuple(r for r in self.value.refs if r not in self.check.refs)
        return self.check.refs + extra

    @property
    def runs(self) -> tuple[RunRef, ...]:
        """The named runs (experiment variants and controllers) the claim needs, in order of mention."""
        return tuple(dict.fromkeys(ref.run for ref in self.refs))


def claims_from(entries: Any, path: Path) -> tuple[Claim, ...]:
    """Validate a robot file's `claims` list (None: no claims) into `Claim`s."""
    if entries is None:
        return ()
    if not isinstance(entries, list):
        raise ClaimsError(f"{path}: claims: expected a list of claims, got {type(entries).__name__}")
    claims: list[Claim] = []
    for index, entry in enumerate(entries):
        claim = _claim(entry, path, f"claims[{index}]")
        if any(c.id == claim.id for c in claims):
            raise ClaimsError(f"{path}: claims[{index}].id: {claim.id!r} is used twice; expected unique ids")
        claims.append(claim)
    return tuple(claims)


def load_claims(path: Path) -> tuple[Claim, ...]:
    """The claims of the robot file at `path`."""
    try:
        data = load_yaml(path)  # the robot-file rules: YAML 1.2 numbers, duplicate keys refused
    except RobotFileError as exc:
        raise ClaimsError(str(exc)) from None
    return claims_from(data.get("claims"), path)


def _claim(entry: Any, path: Path, where: str) -> Claim:
    if not isinstance(entry, Mapping):
        raise ClaimsError(f"{path}: {where}: expected a mapping with {', '.join(REQUIRED)}, got {entry!r}")
    unknown = sorted(set(entry) - set(REQUIRED) - set(OPTIONAL))
    if unknown:
        raise ClaimsError(f"{path}: {where}: unknown key {unknown[0]!r}; allowed: {', '.join(REQUIRED + OPTIONAL)}")
    for key in REQUIRED:
        if not isinstance(entry.get(key), str) or not entry[key].strip():
            raise ClaimsError(f"{path}: {where}.{key}: missing; expected a non-empty string")
    where = f"{where} ({entry['id']})"
    for key in ("value", "why"):
        if key in entry and (not isinstance(entry[key], str) or not entry[key].strip()):
            raise ClaimsError(f"{path}: {where}.{key}: expected a non-empty string, got {entry[key]!r}")
    paper = entry.get("paper")
    if paper is not None and (isinstance(paper, bool) or not isinstance(paper, (int, float, str))):
        raise ClaimsError(f"{path}: {where}.paper: expected the paper's number (or words), got {paper!r}")
    names = ("value", "paper") if "value" in entry else (("paper",) if isinstance(paper, (int, float)) else ())
    try:
        check = parse_check(entry["check"], names)
        value = parse_check(entry["value"]) if "value" in entry else None
    except ExpressionError as exc:
        raise ClaimsError(f"{path}: {where}: {exc}") from None
    if value is not None and len(value.refs) != 1:
        raise ClaimsError(f"{path}: {where}.value: expected exactly one run metric, got {entry['value']!r}")
    return Claim(entry["id"], entry["claim"].strip(), entry["where"].strip(), check, value,
                 float(paper) if isinstance(paper, int) else paper, entry.get("why"))
