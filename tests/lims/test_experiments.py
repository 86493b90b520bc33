"""Experiments 1-5 (paper 000, Sec. IV) in simulation, checked as the ledger's claims.

Every claim of Sec. IV is in robots/lims_elbow/robot.yaml; here they are run once, the README is
checked against the result, and the claims the experiments exist to show must hold.
"""

from __future__ import annotations

import numpy as np
import pytest

from cdm_console.claims.cli import check_robot
from cdm_console.claims.evaluate import ClaimResult, needed_runs, run_of
from cdm_console.claims.readme import stale
from cdm_console.kits.lims_elbow import KIT
from cdm_console.model.lims.dynamics import ElbowDynamics
from cdm_console.sim.runner import run_to_end
from cdm_console.tables import run_job, table_jobs

from .conftest import README, run

MUST_HOLD = (
    "exp1.order.0kg", "exp1.order.0.7kg", "exp1.order.1.5kg", "exp1.no_saturation",
    "exp2.order.2pi", "exp2.order.3pi", "exp2.4pi.window_order", "exp2.tau_others_lower.3pi",
    "exp2.tau_others_lower.4pi", "exp3.sigma_saturated", "exp3.less_overshoot", "exp3.smaller_tau_range",
    "exp4.moves_away", "exp4.within.5nm", "exp4.within.7nm", "exp4.slightly_out.3nm.rig",
    "exp5.stick_broken_by_pid", "exp5.tau_hat.proposed",
)
"""What the experiments are for: the orderings, the bound at 5 and 7 N·m, saturation in Exp 3, the stick."""


@pytest.fixture(scope="module")
def results() -> dict[str, ClaimResult]:
    return {r.claim.id: r for r in check_robot("lims_elbow", workers=2, progress=None)}


def test_the_readme_reports_what_the_ledger_gives(results: dict[str, ClaimResult]) -> None:
    assert stale(README.read_text(encoding="utf-8"), list(results.values())) == [], \
        "README is stale: run cdm-console claims --write-readme README.md"


@pytest.mark.parametrize("claim_id", MUST_HOLD)
def test_the_claims_the_experiments_are_for_hold(results: dict[str, ClaimResult], claim_id: str) -> None:
    result = results[claim_id]
    assert result.holds, f"{claim_id}: {result.numbers} {result.problem or ''}"


def test_every_failing_claim_says_why(results: dict[str, ClaimResult]) -> None:
    assert [r.claim.id for r in results.values() if not r.holds and not r.claim.why] == []


def test_exp5_torque_bound_protects_the_stick_only_with_accurate_kinematics() -> None:
    """tau_m = 2.5 N·m: with the true f_kin the cables cannot press the tip to the 3 N the stick bears
    (k/kbar tau_m - |g| leaves < 0.75 N·m at the tip); with the ideal f_kin its ~1 N·m error breaks it."""
    oracle = run("exp5", "proposed", calibration="oracle", tau_m=2.5)
    assert not oracle["stick_broken"]
    assert oracle["stick_peak_force_n"] < 3.0
    ideal = run("exp5", "proposed", calibration="none", tau_m=2.5)
    assert ideal["stick_broken"]


@pytest.mark.parametrize("tau_m", [5.0, 7.0])
def test_exp4_oracle_keeps_the_torque_bound(tau_m: float) -> None:
    metrics = run("exp4", "proposed", calibration="oracle", tau_m=tau_m)
    assert metrics["tau_exceed_s"] == 0.0
    assert max(abs(metrics["tau_hat_min_nm"]), abs(metrics["tau_hat_max_nm"])) <= tau_m


def test_the_table_and_the_ledger_agree(results: dict[str, ClaimResult]) -> None:
    """`run --experiment all --table` lists every paper run the ledger checks, and a row computed as the
    table computes it gives the ledger's numbers and the same paper number."""
    table_runs = {run_of(e, c, v) for e, c, v in table_jobs(KIT)}
    claims = [r.claim for r in results.values()]
    variant_keys = {e: {k for v in KIT.variants(e) for k in v} for e in KIT.experiments}
    paper_runs = [r for r in needed_runs(claims)
                  if r.calibration == "none" and set(r.overrides) <= variant_keys[r.experiment]]
    assert paper_runs and [r.label() for r in paper_runs if r not in table_runs] == []
    row = run_job("lims_elbow", "exp3", "proposed", {}, "none")
    assert row["health"] == "ok"
    compared = 0
    for result in results.values():
        for ref in result.claim.refs:
            if ref.run == run_of("exp3", "proposed", {}):
                assert result.numbers[ref.label()] == row["metrics"][ref.metric], ref.label()
                compared += 1
    assert compared >= 4
    claim = results["exp3.min_tension.proposed"].claim
    assert KIT.paper_values("exp3", "proposed", {})["min_tension_n"] == claim.paper == 11.08


def test_exp5_held_torque_is_the_bound_scaled_by_k_over_kbar() -> None:
    """The why of exp5.stick_held: held at an unbreakable stick, sigma = -tau_m and (q_tilde -> 0, true
    f_kin known) the cables realise (k / kbar) tau_m (eq. 13 with kbar in q_d), here 30/46 x 5.7 N·m;
    beyond gravity that presses the tip far harder than the 1.2-3 N the paper's stick bears."""
    sim = KIT.build("exp5", "proposed", overrides={"stick_break_n": 100.0}, calibration="oracle")
    run_to_end(sim)
    rec = sim.record()
    held = (rec["t"] > 3.0) & (rec["t"] < 4.0)
    k, kbar, tau_m = sim.params["k_true"], sim.params["kbar"], sim.params["tau_m"]
    assert rec["measurement.tau_hat"][held] == pytest.approx(-k / kbar * tau_m, abs=0.02)
    assert rec["truth.contact_force"][held].min() > 8.0
    assert not sim.metrics()["stick_broken"]


def test_exp3_static_tension_is_the_papers_minimum_to_within_the_steps_excursion() -> None:
    """The why of exp3.min_tension.proposed: before the first step the slack-side cable carries
    F_p - |g(0)| / (2 n d) (g from the Pinocchio model with the 0.7 kg load), 11.3 N,
    so the paper's 11.08 N leaves the steps almost no torque excursion; the sim's saturated steps slacken it."""
    sim = KIT.build("exp3", "proposed")
    run_to_end(sim)
    rec, d = sim.record(), KIT.description
    before = (rec["t"] > 0.5) & (rec["t"] < 1.0)
    slack_side = np.minimum(rec["measurement.f1"], rec["measurement.f2"])
    _, g = ElbowDynamics(d, sim.params["load_kg"]).terms(float(rec["truth.theta"][before].mean()), 0.0)
    static = d.pretension_n - abs(g) / (2.0 * d.n_segments * d.d_m)  # static equilibrium: cable torque = g
    assert slack_side[before] == pytest.approx(static, abs=0.05)
    assert static == pytest.approx(11.3, abs=0.1)
    assert slack_side[rec["t"] > 1.0].min() == 0.0 and sim.metrics()["sigma_saturated_s"] > 0.0
