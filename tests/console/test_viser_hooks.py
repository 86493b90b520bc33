"""The console's reach into viser's internals (cdm_console/console/viser_hooks.py) still finds what it needs.

If a viser upgrade moves any of it, these tests fail by name, rather than access control quietly
letting every request and message through.
"""

from __future__ import annotations

import http
import urllib.error
import urllib.request
from collections.abc import Iterator
from types import SimpleNamespace

import numpy as np
import pytest
import viser
import viser.uplot as uplot
import websockets.asyncio.server as ws_server
from websockets.datastructures import Headers
from websockets.http11 import Response

from cdm_console.console import viser_hooks
from cdm_console.console.viser_hooks import ViserInternalsChanged

from .conftest import wait_until
from .ws_client import hello, open_raw, press

SEEN: list[str] = []


def refuse_secret(connection, request, viser_response):
    """Refuses /secret, lets everything else through to viser, notes what it decided."""
    SEEN.append(request.path)
    if request.path.startswith("/secret"):
        return Response(http.HTTPStatus.FORBIDDEN, "Forbidden", Headers({"Content-Length": "0"}), b"")
    return viser_response()


@pytest.fixture
def server() -> Iterator[viser.ViserServer]:
    original = ws_server.serve
    hooked = viser_hooks.start_server(lambda: viser.ViserServer(host="127.0.0.1", port=0, verbose=False),
                                      refuse_secret)
    assert ws_server.serve is original, "websockets' serve must be restored after the constructor"
    yield hooked
    hooked.stop()


def test_every_http_request_and_handshake_goes_through_the_hook(server: viser.ViserServer) -> None:
    url = f"http://127.0.0.1:{server.get_port()}"
    with urllib.request.urlopen(url + "/", timeout=10) as page:
        assert page.status == 200 and b"<html" in page.read(2000)
    with pytest.raises(urllib.error.HTTPError) as refused:
        urllib.request.urlopen(url + "/secret", timeout=10)
    assert refused.value.code == 403
    with open_raw(url + "/?ws=1"):
        pass
    assert {"/", "/secret", "/?ws=1"} <= set(SEEN)


def test_messages_are_filtered_and_clients_found(server: viser.ViserServer) -> None:
    button = server.gui.add_button("Press")
    pressed: list[int] = []
    button.on_click(lambda event: pressed.append(event.client_id))
    refused: list[str] = []

    def allow(client_id: int, message: object) -> bool:
        """The first press is dropped, everything else goes through."""
        if type(message).__name__ == "GuiUpdateMessage" and not refused:
            refused.append(type(message).__name__)
            return False
        return True

    viser_hooks.filter_messages(server, allow)
    assert viser_hooks.gui_handle(server, viser_hooks.handle_uuid(button)) is button
    with open_raw(f"http://127.0.0.1:{server.get_port()}") as ws:
        hello(ws)
        wait_until(lambda: len(server.get_clients()) == 1)
        client_id = next(iter(server.get_clients()))
        assert viser_hooks.connection_of(server, client_id) is not None
        press(ws, button)
        wait_until(lambda: refused)
        press(ws, button)
        wait_until(lambda: pressed)
        assert pressed == [client_id] and refused == ["GuiUpdateMessage"]
        viser_hooks.close_connection(server, client_id, 4403, "bye")
        wait_until(lambda: not server.get_clients())


def test_missing_internals_fail_loudly() -> None:
    bare = SimpleNamespace(_websock_server=SimpleNamespace(), gui=SimpleNamespace())
    with pytest.raises(ViserInternalsChanged, match=r"viser_hooks\.py needs updating"):
        viser_hooks.filter_messages(bare, lambda *_: True)
    with pytest.raises(ViserInternalsChanged):
        viser_hooks.connection_of(bare, 0)
    with pytest.raises(ViserInternalsChanged):
        viser_hooks.gui_handle(bare, "x")
    with pytest.raises(ViserInternalsChanged):
        viser_hooks.handle_uuid(object())
    with pytest.raises(ViserInternalsChanged):
        viser_hooks.set_pose(SimpleNamespace(), position=(0.0, 0.0, 0.0))
    with pytest.raises(ViserInternalsChanged):
        viser_hooks.set_points(SimpleNamespace(), np.zeros((1, 2, 3)))


def test_uplot_data_set_through_the_hook_is_what_visers_own_assignment_sends(
        server: viser.ViserServer, monkeypatch: pytest.MonkeyPatch) -> None:
    columns = (np.linspace(0.0, 1.0, 50), np.sin(np.linspace(0.0, 1.0, 50)), np.arange(50))  # the last is int
    series = tuple(uplot.Series(label=str(k)) for k in range(3))
    own, hooked = (server.gui.add_uplot(tuple(np.zeros(1) for _ in columns), series) for _ in range(2))
    sent: list[object] = []
    with monkeypatch.context() as patch:
        patch.setattr(server._websock_server, "queue_message", sent.append)
        own.data = columns
        viser_hooks.set_uplot_data(hooked, columns)
    (mine,), (theirs,) = ([m for m in sent if m.uuid == h._impl.uuid] for h in (hooked, own))
    assert mine.updates.keys() == theirs.updates.keys() == {"data"}
    for a, b in zip(mine.updates["data"], theirs.updates["data"], strict=True):
        assert a.dtype == b.dtype == np.float64 and np.array_equal(a, b)
    assert all(np.array_equal(a, b) for a, b in zip(hooked.data, own.data, strict=True))
    hooked.remove()
    with pytest.raises(RuntimeError, match="removed"):
        viser_hooks.set_uplot_data(hooked, columns)


def test_a_pose_set_through_the_hook_is_what_visers_own_assignment_sends(
        server: viser.ViserServer, monkeypatch: pytest.MonkeyPatch) -> None:
    own, hooked = (server.scene.add_frame(name) for name in ("/own", "/hooked"))
    poses = [((0.6, 0.8, 0.0, 0.0), (0.1, 0.2, 0.3)),
             ((0.6, 0.8, 0.0, 0.0), (0.1, 0.2, 0.3 + 1e-12)),  # numerically unchanged: viser sends nothing
             ((1.0, 0.0, 0.0, 0.0), np.array([0.1, 0.2, 0.4]))]
    sent: list[object] = []
    with monkeypatch.context() as patch:
        patch.setattr(server._websock_server, "queue_message", sent.append)
        for wxyz, position in poses:
            own.wxyz, own.position = wxyz, position
            viser_hooks.set_pose(hooked, wxyz=wxyz, position=position)
    mine, theirs = ([(type(m).__name__, getattr(m, "wxyz", None), getattr(m, "position", None), m.owner)
                     for m in sent if m.name == name] for name in ("/hooked", "/own"))
    assert mine == theirs and len(mine) == 4
    assert np.array_equal(hooked.wxyz, own.wxyz) and np.array_equal(hooked.position, own.position)
    with pytest.raises(ValueError, match="length 3"):
        viser_hooks.set_pose(hooked, position=(0.0, 0.0))
    hooked.remove()
    with pytest.raises(RuntimeError, match="removed"):
        viser_hooks.set_pose(hooked, position=(0.0, 0.0, 0.0))


def test_points_set_through_the_hook_are_what_visers_own_assignment_sends(
        server: viser.ViserServer, monkeypatch: pytest.MonkeyPatch) -> None:
    own, hooked = (server.scene.add_line_segments(name, np.zeros((2, 2, 3)), (0, 0, 0)) for name in ("/own", "/hooked"))
    first = np.arange(12.0).reshape(2, 2, 3)
    shapes = [first, first.copy(), np.ones((3, 2, 3))]  # new, unchanged (nothing sent), another shape
    sent: list[object] = []
    with monkeypatch.context() as patch:
        patch.setattr(server._websock_server, "queue_message", sent.append)
        for points in shapes:
            own.points = points
            viser_hooks.set_points(hooked, points)
    mine, theirs = ([m.updates["points"] for m in sent if m.name == name] for name in ("/hooked", "/own"))
    assert len(mine) == len(theirs) == 2
    for a, b in zip(mine, theirs, strict=True):
        assert a.dtype == b.dtype == np.float32 and np.array_equal(a, b)
    assert hooked.points.dtype == own.points.dtype and np.array_equal(hooked.points, own.points)
    shapes[-1][:] = 7.0  # the caller's array is not what the server keeps
    assert np.array_equal(hooked.points, np.ones((3, 2, 3)))
    hooked.remove()
    with pytest.raises(RuntimeError, match="removed"):
        viser_hooks.set_points(hooked, first)
