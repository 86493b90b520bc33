"""The README's reproduction section lists every claim of every robot file, as the ledger words it."""

from __future__ import annotations

from pathlib import Path

import pytest

from cdm_console.claims import readme
from cdm_console.claims.cli import robot_claims, shipped_robots

README = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")


def test_the_section_lists_exactly_the_ledgers_claims() -> None:
    ledger = {c.id for robot in shipped_robots() for c in robot_claims(robot)}
    assert set(readme.rows(README)) == ledger


@pytest.mark.parametrize("robot", shipped_robots())
def test_each_row_has_the_ledgers_words_and_each_failing_claim_its_why(robot: str) -> None:
    rows, text = readme.rows(README), readme.section(README)
    for claim in robot_claims(robot):
        row = rows[claim.id]
        assert (row["claim"], row["where"], row["paper"]) == (
            readme.cell(claim.claim), readme.cell(claim.where), readme.cell(claim.paper)), claim.id
        if row["verdict"] == "fails":
            assert claim.why, f"{claim.id} fails in the README but the ledger gives no why"
            assert f"- `{claim.id}`: {claim.why}" in text, f"{claim.id}: the README's why is not the ledger's"
