"""The README's Zylon rows come from a run of the ledger: verdicts and numbers, not only wording."""

from __future__ import annotations

from pathlib import Path

import pytest

from cdm_console.claims.cli import check_robot
from cdm_console.claims.readme import stale

README = Path(__file__).resolve().parents[2] / "README.md"
PAPER_CASE = ("random_steps.error_below_1e-3", "random_steps.v_non_increasing", "random_steps.condition_46")
"""The paper's own simulation (plant = model, exact continuous state): what Section 2.6.2 and 4 show."""


@pytest.mark.slow
def test_the_readme_reports_the_zylon_claims_as_they_run() -> None:
    results = check_robot("zylon_6dof", workers=2, progress=None)
    assert stale(README.read_text(encoding="utf-8"), results) == [], \
        "README is stale: run cdm-console claims --write-readme README.md"
    held = {r.claim.id for r in results if r.holds}
    assert set(PAPER_CASE) <= held
    assert all(r.claim.why for r in results if not r.holds)
