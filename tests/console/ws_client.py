"""A raw websocket client speaking viser's wire protocol, to test what the server accepts without a browser."""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Iterator
from typing import Any

import msgspec
import viser
from viser import _messages
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import ClientConnection, connect


def ws_url(http_url: str) -> str:
    """The websocket address of a console page address (its query, e.g. the token, kept)."""
    return "ws" + http_url.removeprefix("http")


def open_raw(url: str, *, origin: str | None = None, cookie: str | None = None) -> ClientConnection:
    """Open the viser websocket like a browser tab would (raises websockets' InvalidStatus if refused)."""
    headers = {"Cookie": cookie} if cookie else None
    return connect(ws_url(url), subprotocols=[f"viser-v{viser.__version__}"], origin=origin,
                   additional_headers=headers, open_timeout=30, max_size=None)


def send(connection: ClientConnection, message: Any) -> None:
    """Send one viser message as the browser client encodes it."""
    connection.send(msgspec.msgpack.encode(message.as_serializable_dict()))


def press(connection: ClientConnection, handle: Any, value: Any = True) -> None:
    """What a browser sends when a button is pressed or a widget set (a button group's value is its label)."""
    from cdm_console.console.viser_hooks import handle_uuid

    send(connection, _messages.GuiUpdateMessage(handle_uuid(handle), {"value": value}))


def hello(connection: ClientConnection) -> None:
    """The first camera message, after which viser counts the tab as connected."""
    send(connection, _messages.ViewerCameraMessage(
        wxyz=(1.0, 0.0, 0.0, 0.0), position=(0.0, 0.0, 1.0), fov=1.0, near=0.01, far=100.0,
        image_height=480, image_width=640, look_at=(0.0, 0.0, 0.0), up_direction=(0.0, 0.0, 1.0)))


@contextlib.contextmanager
def watching(app: Any) -> Iterator[ClientConnection]:
    """One tab on `app` (a raw client that reads everything sent): the console draws only while tabs are open."""
    before = set(app.server.get_clients())
    connection = open_raw(app.url)
    hello(connection)
    reader = threading.Thread(target=_drain, args=(connection,), daemon=True)
    reader.start()
    deadline = time.monotonic() + 30.0
    while not set(app.server.get_clients()) - before:
        if time.monotonic() > deadline:
            raise AssertionError("the tab never connected")
        time.sleep(0.01)
    try:
        yield connection
    finally:
        connection.close()
        reader.join(timeout=5.0)


def _drain(connection: ClientConnection) -> None:
    """Read (and drop) what the server sends, as a browser would, until the connection closes."""
    with contextlib.suppress(ConnectionClosed):
        for _ in connection:
            pass
