"""Sharing the console in the browser: the refusal page, an observer that cannot steer, an operator that
does, and the audit in the Status tab naming both.

Each role opens in its own browser context (its own cookie jar), as two people on two machines would.
"""

from __future__ import annotations

import re
from collections.abc import Iterator

import pytest
from console.conftest import wait_until
from playwright.sync_api import Browser, Page, expect

from cdm_console.console.access import OBSERVER, OPERATOR, AccessControl
from cdm_console.console.app import ConsoleApp

from .conftest import VIEWPORT
from .operator import open_tab, widget_id

pytestmark = [pytest.mark.browser, pytest.mark.timeout(240)]


@pytest.fixture(scope="module")
def shared() -> Iterator[ConsoleApp]:
    """The LIMS console asking for tokens (as off loopback), paused so only a press can start it."""
    app = ConsoleApp("lims_elbow", port=0, start_paused=True,
                     access=AccessControl("127.0.0.1", require_token=True)).start()
    yield app
    app.stop()


def open_as(browser: Browser, app: ConsoleApp, role: str) -> Page:
    """A tab opened from the link of `role`, in a fresh browser context, once its role is shown."""
    page = browser.new_context(viewport=VIEWPORT).new_page()
    page.goto(app.sharing.access.link(role))
    page.get_by_text(re.compile(f"^{role.capitalize()}")).first.wait_for(timeout=60_000)
    return page


def clients_with_role(app: ConsoleApp, role: str) -> list[int]:
    return [client_id for client_id in app.server.get_clients() if app.sharing.role(client_id) == role]


def test_a_page_without_the_token_sees_the_refusal_page(shared: ConsoleApp, browser: Browser) -> None:
    page = browser.new_context(viewport=VIEWPORT).new_page()
    response = page.goto(shared.url)
    assert response is not None and response.status == 403
    expect(page.get_by_role("heading", name="This console needs its access token")).to_be_visible()
    assert page.locator("canvas").count() == 0
    page.context.close()


def test_an_observer_cannot_steer_an_operator_does_and_the_audit_shows_both(shared: ConsoleApp,
                                                                           browser: Browser) -> None:
    observer = open_as(browser, shared, OBSERVER)
    wait_until(lambda: clients_with_role(shared, OBSERVER))
    observer_id = clients_with_role(shared, OBSERVER)[0]
    start = observer.get_by_role("button", name="Start", exact=True)
    expect(start).to_have_css("pointer-events", "none", timeout=30_000)  # greyed out and not clickable
    start.click(force=True)  # a click where the button is lands on the panel behind it
    start.dispatch_event("click")  # a click forced onto the button itself: the server refuses it
    wait_until(lambda: shared.sharing.refused[observer_id] >= 1)
    open_tab(observer, "Tune")
    tau_m = observer.locator(f'[id="{widget_id(observer, "τ_m — joint-torque bound [N·m]")}"]')
    expect(tau_m).to_have_css("pointer-events", "none", timeout=30_000)
    assert shared.runtime.paused and shared.runtime.status().t == 0.0
    open_tab(observer, "Sessions")  # the list it cannot open as a dropdown is shown as text
    expect(observer.get_by_text(re.compile(r"\(view only\): "))).to_be_visible(timeout=30_000)

    observer.context.close()  # one software-rendered 3D view at a time: a loaded machine stalls on two

    operator = open_as(browser, shared, OPERATOR)
    operator.get_by_role("button", name="Start", exact=True).click(timeout=60_000)
    wait_until(lambda: not shared.runtime.paused)
    open_tab(operator, "Status")
    expect(operator.get_by_text(re.compile(r"operator.*pressed Run: Start"))).to_be_visible(timeout=30_000)
    expect(operator.get_by_text(re.compile(r"observer.*refused \(does not steer\): pressed Run: Start"))
           ).to_be_visible(timeout=30_000)
    operator.context.close()
