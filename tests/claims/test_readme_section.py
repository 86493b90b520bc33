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



def _bad_readme(folder: Path, kind: str) -> Path:
    """A README path of the given kind of wrong: missing, a folder, no markers, not UTF-8."""
    contents = {"plain": b"# no markers\n", "latin": b"caf\xe9"}
    if kind in contents:
        (folder / f"{kind}.md").write_bytes(contents[kind])
    return folder if kind == "folder" else folder / f"{kind}.md"


@pytest.mark.parametrize(("kind", "message"), [
    ("missing", "cannot read it"), ("folder", "cannot read it"), ("plain", "no claims section"), ("latin", "UTF-8")])
def test_a_bad_readme_path_is_refused_before_any_claim_runs(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], kind: str,
        message: str) -> None:
    from cdm_console import cli
    from cdm_console.claims import cli as claims_cli

    def no_runs(*_args: object, **_kwargs: object) -> None:
        raise AssertionError("a claim ran before the README path was checked")

    monkeypatch.setattr(claims_cli, "check_robot", no_runs)
    code = cli.main(["claims", "--write-readme", str(_bad_readme(tmp_path, kind))])
    error = capsys.readouterr().err.strip()
    assert code != 0 and message in error and "--write-readme" in error and len(error.splitlines()) == 1, error
