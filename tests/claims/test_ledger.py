"""The claims format: parsing checks, validating ledgers (one-line errors), judging claims."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from cdm_console.claims.evaluate import judge, needed_runs
from cdm_console.claims.expression import ExpressionError, RunRef, parse_check
from cdm_console.claims.ledger import ClaimsError, claims_from, load_claims
from cdm_console.registry import robot_names

FILE = Path("robot.yaml")


def test_a_check_names_runs_by_experiment_variant_and_controller() -> None:
    check = parse_check("exp1[load_kg=0.7, calibration=oracle].proposed.mae_deg < 2 * exp1.pid.mae_deg")
    first, second = check.refs
    assert first.run == RunRef("exp1", "proposed", (("calibration", "oracle"), ("load_kg", 0.7)))
    assert first.run.overrides == {"load_kg": 0.7} and first.run.calibration == "oracle"
    assert second.run == RunRef("exp1", "pid") and second.metric == "mae_deg"
    assert check.evaluate({first: 0.01, second: 0.02}) is True
    assert check.evaluate({first: 0.05, second: 0.02}) is False


@pytest.mark.parametrize("text", [
    "__import__('os').system('true') or exp1.pid.mae_deg",
    "exp1.pid.mae_deg.real > 0",
    "exp1.pid.mae_deg > len('x')",
    "exp1.pid.mae_deg > 'a'",
    "1 < 2",
    "exp1[load_kg].pid.mae_deg > 0",
    "exp1.pid.mae_deg >",
])
def test_anything_outside_the_grammar_is_refused(text: str) -> None:
    with pytest.raises(ExpressionError, match=r"check|variant"):
        parse_check(text)


def _entry(**changes: object) -> dict:
    entry = {"id": "c1", "claim": "PID is worse", "where": "Table I",
             "check": "exp1.proposed.mae_deg < exp1.pid.mae_deg"}
    entry.update(changes)
    return {k: v for k, v in entry.items() if v is not None}


@pytest.mark.parametrize(("changes", "message"), [
    ({"check": None}, r"claims\[0\]\.check: missing"),
    ({"colour": "red"}, r"claims\[0\]: unknown key 'colour'"),
    ({"check": "exp1.pid.mae_deg <"}, r"claims\[0\] \(c1\): check"),
    ({"paper": [1, 2]}, r"claims\[0\] \(c1\)\.paper: expected"),
    ({"value": "exp1.pid.mae_deg + exp1.proposed.mae_deg"}, r"\.value: expected exactly one run metric"),
])
def test_a_bad_claim_is_refused_naming_the_file_and_field(changes: dict, message: str) -> None:
    with pytest.raises(ClaimsError, match=message) as error:
        claims_from([_entry(**changes)], FILE)
    assert str(error.value).startswith("robot.yaml: ")


def test_ids_are_unique_and_the_list_is_a_list() -> None:
    with pytest.raises(ClaimsError, match=r"claims\[1\]\.id: 'c1' is used twice"):
        claims_from([_entry(), _entry()], FILE)
    with pytest.raises(ClaimsError, match="claims: expected a list"):
        claims_from({"c1": _entry()}, FILE)
    assert claims_from(None, FILE) == ()


def test_value_and_paper_are_names_in_the_check() -> None:
    (claim,) = claims_from([_entry(value="exp1.proposed.mae_deg", paper=0.012, check="value <= paper")], FILE)
    run = RunRef("exp1", "proposed")
    assert judge(claim, {run: {"mae_deg": 0.002, "health": "ok"}}).holds
    result = judge(claim, {run: {"mae_deg": 0.02, "health": "ok"}})
    assert not result.holds and result.value == 0.02 and result.numbers == {"exp1.proposed.mae_deg": 0.02}


def test_a_stopped_run_or_a_missing_metric_fails_and_says_why() -> None:
    (claim,) = claims_from([_entry()], FILE)
    runs = needed_runs([claim])
    assert runs == [RunRef("exp1", "proposed"), RunRef("exp1", "pid")]
    stopped = judge(claim, {runs[0]: {"mae_deg": 0.1, "health": "diverged at t = 1 s"}, runs[1]: {"mae_deg": 1.0}})
    assert not stopped.holds and "exp1.proposed stopped: diverged" in stopped.problem
    missing = judge(claim, {runs[0]: {"mae_deg": 0.1, "health": "ok"}, runs[1]: {"health": "ok"}})
    assert not missing.holds and "has no metric 'mae_deg'" in missing.problem


@pytest.mark.parametrize("robot", robot_names())
def test_every_shipped_ledger_loads_and_names_real_runs(robot: str) -> None:
    from cdm_console.claims.cli import robot_claims

    claims = robot_claims(robot)
    assert claims, f"{robot} has no claims"
    assert all(claim.runs and claim.where for claim in claims)


def test_a_ledger_file_that_is_not_yaml_is_one_line(tmp_path: Path) -> None:
    path = tmp_path / "robot.yaml"
    path.write_text("claims: [\n", encoding="utf-8")
    with pytest.raises(ClaimsError, match=r"robot\.yaml: not valid YAML: line 2, column 1"):
        load_claims(path)


def test_the_table_and_the_claims_run_the_same_runs_the_same_way() -> None:
    """`run --experiment all --table` and `claims` share run_metrics: the same run gives the same numbers,
    and every run of the table that a LIMS claim names is the table's own variant."""
    from cdm_console.claims.cli import robot_claims
    from cdm_console.claims.runs import run_metrics
    from cdm_console.kits.lims_elbow import KIT
    from cdm_console.tables import run_job, table_jobs

    named = {(r.experiment, r.controller, r.variant) for r in needed_runs(robot_claims("lims_elbow"))}
    papers = {controller for _, controller, _ in named}  # plug-in controllers are not the paper's
    table = {(e, c, tuple(sorted(v.items()))) for e, c, v in table_jobs(KIT) if c in papers}
    assert table <= named  # every table cell of the paper's controllers is checked by at least one claim
    cell = run_job("lims_elbow", "exp5", "pid", {}, "none")
    assert {**cell["metrics"], "health": cell["health"]} == run_metrics("lims_elbow", "exp5", {}, "pid")


def _ledger_with(tmp_path: Path, variant: str) -> Path:
    """A copy of the LIMS robot file whose only claim runs exp4 with `variant`."""
    from cdm_console.kits.lims_elbow import KIT

    text = KIT.robot_file.read_text(encoding="utf-8").split("\nclaims:\n")[0]
    claim = (f'\nclaims:\n  - {{id: c1, claim: "rig", where: "Sec. IV", '
             f'value: "exp4[{variant}].proposed.q_tilde_max_deg", check: "value > 0"}}\n')
    shutil.copytree(KIT.robot_file.parent, tmp_path / "lims", dirs_exist_ok=True)
    path = tmp_path / "lims" / "robot.yaml"
    path.write_text(text + claim, encoding="utf-8")
    return path


def test_a_variant_may_name_the_robot_files_number(tmp_path: Path) -> None:
    """`@sensors.joint_encoder_bits` reads the rig's value where it lives (one home), in its unit."""
    from cdm_console.claims.cli import kit_claims
    from cdm_console.kits.lims_elbow import KIT

    path = _ledger_with(tmp_path, "joint_encoder_bits=@sensors.joint_encoder_bits, "
                                  "tension_resolution_n=@sensors.tension_resolution")
    (claim,) = kit_claims(KIT.with_robot_file(path))
    d = KIT.description
    assert claim.runs[0].overrides == {"joint_encoder_bits": d.joint_encoder_bits,
                                       "tension_resolution_n": d.tension_resolution_n}


@pytest.mark.parametrize(("variant", "message"), [
    ("joint_encoder_bits=@sensors.no_such_field", r"expected a \{value, unit\} entry"),
    ("tension_resolution_n=@geometry.rho", r"the robot file gives it in 'mm', the parameter is in 'N'"),
    ("joint_encoder_bits=@sensors", r"expected @SECTION\.FIELD"),
])
def test_a_bad_robot_file_reference_is_one_line(tmp_path: Path, variant: str, message: str) -> None:
    from cdm_console.claims.cli import kit_claims
    from cdm_console.kits.lims_elbow import KIT

    with pytest.raises(ClaimsError, match=message) as error:
        kit_claims(KIT.with_robot_file(_ledger_with(tmp_path, variant)))
    assert "\n" not in str(error.value) and "c1" in str(error.value)
