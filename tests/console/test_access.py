"""Access control with real connections: tokens, roles and the Origin rule, checked by raw HTTP and websocket clients.

Every refused attempt must leave the run exactly as it was; the operator's own press (the positive
control) shows the same messages do steer when they come with the operator's token.
"""

from __future__ import annotations

import urllib.error
import urllib.request
from collections.abc import Iterator

import numpy as np
import pytest
from viser import _messages
from websockets.exceptions import InvalidStatus

from cdm_console.console.access import OBSERVER, OPERATOR, AccessControl, is_loopback, normalised_origin
from cdm_console.console.app import ConsoleApp
from cdm_console.console.sessions_tab import session_summary
from cdm_console.sessions.session import load_session

from .conftest import load_kit, wait_until
from .ws_client import hello, open_raw, press, send


@pytest.fixture
def shared() -> Iterator[ConsoleApp]:
    """A paused console on loopback that asks for tokens (as it does off loopback)."""
    app = ConsoleApp("pendulum", port=0, kit_loader=load_kit, robots=["pendulum", "pendulum2"], apply_interval_s=0.05,
                     start_paused=True, access=AccessControl("127.0.0.1", require_token=True)).start()
    yield app
    app.stop()


def own_origin(app: ConsoleApp) -> str:
    return f"http://127.0.0.1:{app.port}"


def run_state(app: ConsoleApp) -> tuple:
    sim = app.runtime.sim
    assert sim is not None
    return (app.runtime.paused, sim.t, app.runtime.spec, sim.params.as_dict(), app.runtime.drag_target)


def test_the_rules() -> None:
    assert not AccessControl("127.0.0.1").required and not AccessControl("::1").required
    assert AccessControl("0.0.0.0").required and AccessControl("192.168.1.5").required
    assert AccessControl("127.0.0.1", token="abc").required
    assert is_loopback("localhost") and not is_loopback("0.0.0.0")
    access = AccessControl("0.0.0.0", token="operator-secret")
    access.port = 8080
    assert access.link(OPERATOR, "rig").endswith(":8080/?token=operator-secret")
    assert "operator-secret" not in access.link(OBSERVER, "rig") and len(access.link(OBSERVER, "rig")) > 40
    assert access.origin_allowed("http://rig:8080", "rig:8080")
    assert not access.origin_allowed("http://evil.example", "rig:8080")
    loopback = AccessControl("127.0.0.1", allowed_origins=["https://proxy.lab"])
    loopback.port = 8080
    assert loopback.origin_allowed("http://localhost:8080", "evil.example:8080")
    assert not loopback.origin_allowed("http://evil.example:8080", "evil.example:8080")  # DNS rebinding
    assert loopback.origin_allowed("https://proxy.lab:443", "127.0.0.1:8080") and loopback.origin_allowed(None, None)
    with pytest.raises(ValueError, match="not an origin"):
        normalised_origin("proxy.lab/path")
    with pytest.raises(ValueError, match="must differ"):
        AccessControl("0.0.0.0", token="same", observer_token="same")


def test_the_page_needs_the_token_and_then_keeps_it_in_a_cookie(shared: ConsoleApp) -> None:
    with pytest.raises(urllib.error.HTTPError) as refused:
        urllib.request.urlopen(shared.url, timeout=10)
    assert refused.value.code == 403 and b"needs its access token" in refused.value.read()
    with pytest.raises(urllib.error.HTTPError):
        urllib.request.urlopen(shared.url + "/?token=wrong", timeout=10)
    link = shared.sharing.access.link(OPERATOR)
    with urllib.request.urlopen(link, timeout=10) as response:
        cookie = response.headers["Set-Cookie"].split(";")[0]
        assert response.status == 200 and "HttpOnly" in response.headers["Set-Cookie"]
    request = urllib.request.Request(shared.url, headers={"Cookie": cookie})
    with urllib.request.urlopen(request, timeout=10) as response:
        assert response.status == 200


@pytest.mark.parametrize("token", [None, "wrong"])
def test_a_websocket_without_a_valid_token_is_refused_before_anything_is_sent(shared: ConsoleApp,
                                                                               token: str | None) -> None:
    url = shared.url + ("" if token is None else f"/?token={token}")
    with pytest.raises(InvalidStatus) as refused:
        open_raw(url, origin=own_origin(shared))
    assert refused.value.response.status_code == 403
    assert not shared.server.get_clients()


def test_a_foreign_origin_is_refused_even_with_the_token(shared: ConsoleApp) -> None:
    with pytest.raises(InvalidStatus) as refused:
        open_raw(shared.sharing.access.link(OPERATOR), origin="http://evil.example")
    assert refused.value.response.status_code == 403


def test_a_foreign_origin_is_refused_on_plain_loopback(app: ConsoleApp) -> None:
    with pytest.raises(InvalidStatus):
        open_raw(app.url, origin="http://evil.example:8080")
    with open_raw(app.url, origin=f"http://localhost:{app.port}") as ws:
        hello(ws)
        press(ws, app.run_panel.buttons, "Start")
        wait_until(lambda: not app.runtime.paused)


def test_an_observer_changes_nothing_and_the_operator_steers(shared: ConsoleApp) -> None:
    access = shared.sharing.access
    before = run_state(shared)
    assert shared.tune.widgets is not None
    amplitude = shared.tune.widgets.handles["amplitude"]
    with open_raw(access.link(OBSERVER), origin=own_origin(shared)) as observer:
        hello(observer)
        wait_until(lambda: len(shared.server.get_clients()) == 1)
        observer_id = next(iter(shared.server.get_clients()))
        attempts = [
            lambda: press(observer, shared.run_panel.buttons, "Start"),
            lambda: press(observer, shared.run_panel.buttons, "Reset"),
            lambda: press(observer, shared.run_panel.robot, "pendulum2"),
            lambda: press(observer, amplitude, 33.0),
            lambda: press(observer, shared.sessions.actions, "Delete"),
            lambda: send(observer, _messages.SceneNodeDragMessage(
                phase="start", name="/drag/handle", instance_index=None, start_position=(0.0, 0.0, 0.0),
                start_screen_pos=(0.0, 0.0), end_position=(0.0, 0.0, -0.3), end_screen_pos=(0.0, 0.0),
                button="left", modifier=None)),
            lambda: send(observer, _messages.ShareUrlRequest()),
        ]
        for attempt in attempts:
            attempt()
        wait_until(lambda: shared.sharing.refused[observer_id] >= len(attempts))
        assert run_state(shared) == before and amplitude.value == before[3]["amplitude"]
        assert shared.run_panel.robot.value == "pendulum"
    with open_raw(access.link(OPERATOR), origin=own_origin(shared)) as operator:
        hello(operator)
        press(operator, amplitude, 33.0)
        press(operator, shared.sessions.actions, "Refresh")
        press(operator, shared.run_panel.buttons, "Start")
        wait_until(lambda: not shared.runtime.paused)
        wait_until(lambda: shared.runtime.sim.params.values["amplitude"] == 33.0)
    actions = [(e.actor.role, e.action) for e in shared.sharing.audit.events()]
    assert ("operator", "pressed Run: Start") in actions and ("operator", "set amplitude = 33.0") in actions
    assert ("operator", "pressed Actions: Refresh (session (none))") in actions
    refused = [action for role, action in actions if role == "observer"]
    assert refused[0] == "refused (does not steer): pressed Run: Start"
    assert all(action.startswith("refused") for action in refused)
    assert np.isfinite(shared.runtime.sim.t)


def test_a_recorded_session_names_who_changed_each_parameter(shared: ConsoleApp, tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("CDM_CONSOLE_SESSIONS", str(tmp_path))
    assert shared.tune.widgets is not None
    amplitude = shared.tune.widgets.handles["amplitude"]
    with open_raw(shared.sharing.access.link(OPERATOR), origin=own_origin(shared)) as operator:
        hello(operator)
        wait_until(lambda: len(shared.server.get_clients()) == 1)
        (client_id,) = shared.server.get_clients()
        shared.sessions.start_recording("who")
        shared.runtime.resume()
        press(operator, amplitude, 33.0)
        wait_until(lambda: shared.runtime.sim.param_changes())
        shared.runtime.set_param("load_mass", 0.5)  # the server's own change: nobody to name
        wait_until(lambda: len(shared.runtime.sim.param_changes()) == 2)
        shared.sessions.stop_recording()
    session = load_session("who", tmp_path)
    assert [(c["name"], c.get("by")) for c in session.param_changes] == [
        ("amplitude", {"client": client_id, "role": "operator", "address": "127.0.0.1"}), ("load_mass", None)]
    assert f"amplitude = 33.0 (by client {client_id}, operator, 127.0.0.1)" in session_summary(session)


def test_rotating_the_tokens_disconnects_the_old_links_but_not_the_operator_who_rotated(shared: ConsoleApp) -> None:
    access, panel, origin = shared.sharing.access, shared.sharing_panel, own_origin(shared)
    old_operator, old_observer = access.link(OPERATOR), access.link(OBSERVER)
    with open_raw(old_operator, origin=origin) as operator, open_raw(old_observer, origin=origin) as observer:
        hello(operator)
        wait_until(lambda: len(panel._tabs) == 1)
        (operator_id,) = panel._tabs
        wait_until(lambda: panel._tabs[operator_id].links is not None)
        hello(observer)
        wait_until(lambda: len(panel._tabs) == 2)
        press(operator, panel._tabs[operator_id].links, "Rotate tokens")
        wait_until(lambda: list(panel._tabs) == [operator_id])  # the observer was disconnected
        assert access.link(OPERATOR) != old_operator and access.link(OBSERVER) != old_observer
        press(operator, shared.run_panel.buttons, "Start")
        wait_until(lambda: not shared.runtime.paused)
    for stale in (old_operator, old_observer):
        with pytest.raises(InvalidStatus):
            open_raw(stale, origin=origin)
    with open_raw(access.link(OBSERVER), origin=origin):
        pass
    assert "rotated the access tokens (old links no longer work)" in [e.action for e in shared.sharing.audit.events()]
