"""Run variants that name a number of the robot file (``joint_encoder_bits=@sensors.joint_encoder_bits``).

A claim about the rig's sensors then reads them where they live, in the robot file's `sensors`
section, instead of repeating them. The number is taken in the file's unit, which must be the
declared parameter's; anything else is refused in one line naming the claim.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from cdm_console.claims.expression import Check, MetricRef, RunRef
from cdm_console.claims.ledger import Claim, ClaimsError

UNITLESS = ("", "-")


def resolve(claim: Claim, data: dict[str, Any], kit: Any, where: str) -> Claim:
    """The claim with every ``@SECTION.FIELD`` variant value replaced by the robot file's number."""
    def run(ref: RunRef) -> RunRef:
        if not any(_named(value) for _, value in ref.variant):
            return ref
        units = {p.name: p.unit for p in kit.declared_params(ref.experiment, ref.controller)}
        pairs = tuple(sorted((name, _number(name, value, data, units, f"{where}: claim {claim.id}") if _named(value)
                             else value) for name, value in ref.variant))
        return replace(ref, variant=pairs)

    def check(item: Check | None) -> Check | None:
        if item is None:
            return None
        return replace(item, refs=tuple(MetricRef(run(r.run), r.metric) for r in item.refs))

    return replace(claim, check=check(claim.check), value=check(claim.value))


def _named(value: Any) -> bool:
    return isinstance(value, str) and value.startswith("@")


def _number(name: str, value: str, data: dict[str, Any], units: dict[str, str], where: str) -> float | int:
    node: Any = data
    for key in value[1:].split("."):
        node = node.get(key) if isinstance(node, dict) else None
    if not isinstance(node, dict) or isinstance(node.get("value"), bool) or \
            not isinstance(node.get("value"), (int, float)):
        raise ClaimsError(f"{where}: {name}={value}: expected a {{value, unit}} entry of the robot file there")
    if name not in units:
        raise ClaimsError(f"{where}: {name}={value}: {name} is not a declared parameter of this run")
    file_unit, unit = str(node.get("unit", "")), units[name]
    if file_unit != unit and not (file_unit in UNITLESS and unit in UNITLESS):
        raise ClaimsError(f"{where}: {name}={value}: the robot file gives it in {file_unit!r}, "
                          f"the parameter is in {unit!r}; expected the same unit")
    return node["value"]
