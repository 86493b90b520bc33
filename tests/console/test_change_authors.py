"""ChangeAuthors: each logged parameter change is matched to whoever asked for it, in order."""

from __future__ import annotations

from cdm_console.console.change_authors import ChangeAuthors

ALICE, BOB = {"client": 1}, {"client": 2}


def test_authors_follow_the_log_and_a_change_nobody_queued_has_none() -> None:
    authors = ChangeAuthors()
    authors.queued("kp", ALICE)
    authors.queued("kd", BOB)
    log = [(0.1, "kp", 1.0), (0.1, "tau_m", 2.0), (0.2, "kd", 3.0)]  # tau_m was set by the server directly
    authors.sync(log[:2])
    authors.sync(log)
    assert [authors.author(i) for i in range(4)] == [ALICE, None, BOB, None]


def test_a_reset_forgets_the_waiting_and_the_logged() -> None:
    authors = ChangeAuthors()
    authors.queued("kp", ALICE)
    authors.restart()  # the reset applied the waiting kp unlogged
    authors.sync([(0.5, "kp", 2.0)])
    assert authors.author(0) is None
