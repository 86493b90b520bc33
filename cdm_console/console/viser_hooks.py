"""The only places the console reaches into viser's server; each is checked by tests/console/test_viser_hooks.py.

viser 1.1 has no public hook to decide on an HTTP request or a websocket handshake before it is
served, nor to drop a client's message before viser applies it to the shared GUI. The console's
access control needs both, so this module provides them on top of viser's internals — and fails
loudly (RuntimeError naming this file) when those internals are not where they were.
"""

from __future__ import annotations

import asyncio
import inspect
import threading
from collections.abc import Callable
from typing import Any

import numpy as np
import viser
import viser._messages as viser_messages
import websockets.asyncio.server as ws_server
from websockets.asyncio.server import ServerConnection
from websockets.http11 import Request, Response

ViserResponse = Callable[[], "Response | None"]
"""viser's own answer to the request being decided (the page, an asset, or None to go on with a handshake)."""
RequestHook = Callable[[ServerConnection, Request, ViserResponse], "Response | None"]
"""Decides an HTTP request or websocket handshake: a Response refuses or answers it, None lets it through."""
MessageFilter = Callable[[int, Any], bool]
"""Whether a message from client `id` may reach viser's shared handlers."""

_CONSTRUCT_LOCK = threading.Lock()


class ViserInternalsChanged(RuntimeError):
    """viser no longer has the internals this module relies on."""

    def __init__(self, what: str) -> None:
        super().__init__(f"viser {viser.__version__}: {what}; cdm_console/console/viser_hooks.py needs updating")


def start_server(make: Callable[[], viser.ViserServer], hook: RequestHook) -> viser.ViserServer:
    """Build a viser server (with `make`) whose every HTTP request and websocket handshake first goes through `hook`.

    viser opens its server with `websockets.asyncio.server.serve(..., process_request=...)` from a
    background thread that the constructor waits for, so the hook is composed in by wrapping
    `serve` for the duration of the constructor only (under a lock; restored afterwards).
    """
    original = ws_server.serve
    composed_for: list[object] = []

    class HookedServe(original):  # type: ignore[misc, valid-type]
        def __init__(self, *args: Any, process_request: Any = None, **kwargs: Any) -> None:
            def decide(connection: ServerConnection, request: Request) -> Response | None:
                return hook(connection, request, lambda: None if process_request is None
                            else process_request(connection, request))

            composed_for.append(process_request)
            super().__init__(*args, process_request=decide, **kwargs)

    with _CONSTRUCT_LOCK:
        ws_server.serve = HookedServe
        try:
            server = make()
        finally:
            ws_server.serve = original
    if not composed_for:
        server.stop()
        raise ViserInternalsChanged("the server was not opened through websockets.asyncio.server.serve")
    return server


def filter_messages(server: viser.ViserServer, allow: MessageFilter) -> None:
    """Drop every message from a client that `allow(client_id, message)` refuses, before viser's shared
    handlers (GUI, scene) see it. A client's own handlers (its camera, its client-scoped GUI) still run."""
    websock = getattr(server, "_websock_server", None)
    original = getattr(websock, "_handle_incoming_message", None)
    if original is None or not inspect.iscoroutinefunction(original):
        raise ViserInternalsChanged("the server has no coroutine _websock_server._handle_incoming_message")

    async def filtered(client_id: int, message: Any) -> None:
        if allow(client_id, message):
            await original(client_id, message)

    websock._handle_incoming_message = filtered


def connection_of(server: viser.ViserServer, client_id: int) -> ServerConnection | None:
    """The websocket connection of a connected client (None once it is gone)."""
    live = getattr(server._websock_server, "_live_connections", None)
    if not isinstance(live, dict):
        raise ViserInternalsChanged("the server keeps no _websock_server._live_connections")
    return live.get(client_id)


def close_connection(server: viser.ViserServer, client_id: int, code: int, reason: str) -> None:
    """Close one client's websocket from any thread (its tab shows viser's reconnect screen)."""
    connection = connection_of(server, client_id)
    loop = server._websock_server._background_event_loop
    if connection is not None and loop is not None:
        asyncio.run_coroutine_threadsafe(connection.close(code, reason), loop)


def gui_handle(server: viser.ViserServer, uuid: str) -> Any | None:
    """The shared GUI input handle a GuiUpdateMessage is addressed to (None if unknown or removed)."""
    handles = getattr(server.gui, "_gui_input_handle_from_uuid", None)
    if not isinstance(handles, dict):
        raise ViserInternalsChanged("the GUI keeps no _gui_input_handle_from_uuid")
    return handles.get(uuid)


def handle_uuid(handle: Any) -> str:
    """The id viser gives a widget, which is also its DOM id in the browser."""
    uuid = getattr(getattr(handle, "_impl", None), "uuid", None)
    if not isinstance(uuid, str):
        raise ViserInternalsChanged("a GUI handle has no _impl.uuid")
    return uuid


def urdf_joint_frames(urdf: Any) -> tuple[list[Any], list[viser.SceneNodeHandle], float]:
    """The yourdfpy joints a `ViserUrdf` poses, the scene frame of each (in the same order) and its scale
    (checked against viser's own `update_cfg` by tests/console/test_urdf_pose.py)."""
    joints = getattr(urdf, "_joint_map_values", None)
    frames = getattr(urdf, "_joint_frames", None)
    scale = getattr(urdf, "_scale", None)
    if not isinstance(joints, list) or not isinstance(frames, list) or len(joints) != len(frames):
        raise ViserInternalsChanged("ViserUrdf keeps no _joint_map_values paired with _joint_frames")
    if not isinstance(scale, (int, float)) or not all(isinstance(f, viser.SceneNodeHandle) for f in frames):
        raise ViserInternalsChanged("ViserUrdf's joint frames are not scene nodes with a numeric _scale")
    return joints, frames, float(scale)


def set_uplot_data(handle: viser.GuiUplotHandle, columns: tuple[np.ndarray, ...]) -> None:
    """`handle.data = columns` without viser's per-assignment type casting (~90 µs a chart: it builds
    numpy typing aliases for every comparison). The columns must be new float64 arrays nobody changes
    afterwards; viser's own assignment keeps them the same way for a tuple. A removed chart is refused
    as viser refuses it."""
    impl = getattr(handle, "_impl", None)
    props = getattr(impl, "props", None)
    queue = getattr(handle, "_queue_update", None)
    if props is None or not hasattr(props, "data") or not callable(queue) or not hasattr(impl, "removed"):
        raise ViserInternalsChanged("a uPlot handle has no _impl.props.data, _impl.removed or _queue_update")
    if impl.removed:
        raise RuntimeError("Cannot assign to 'data' on a removed GuiUplotHandle.")
    data = tuple(np.asarray(column, dtype=np.float64) for column in columns)
    props.data = data
    queue("data", data)


def _close(values: tuple[float, ...], current: np.ndarray) -> bool:
    """`np.allclose(values, current)` (its default tolerances) for a few floats, in a fraction of its time."""
    return all(v == c or abs(v - c) <= 1e-8 + 1e-5 * abs(c) for v, c in zip(values, current.tolist(), strict=True))


def set_pose(handle: viser.SceneNodeHandle, *, wxyz: tuple[float, ...] | None = None,
             position: tuple[float, ...] | np.ndarray | None = None) -> None:
    """`handle.wxyz = wxyz` and `handle.position = position` without viser's numpy round trip (np.allclose
    alone costs ~20 µs an assignment): the same skip of a value close to the shown one, the same messages.
    A removed node is refused as viser refuses it."""
    impl = getattr(handle, "_impl", None)
    queue = getattr(getattr(impl, "api", None), "_queue_scene_message", None)
    if not callable(queue) or not all(hasattr(impl, name) for name in ("wxyz", "position", "name", "removed")):
        raise ViserInternalsChanged("a scene node handle has no _impl.wxyz, .position, .name, .removed or "
                                    "_impl.api._queue_scene_message")
    if impl.removed:
        raise RuntimeError(f"Cannot assign to a removed {type(handle).__name__}.")
    for value, current, message in ((wxyz, impl.wxyz, viser_messages.SetOrientationMessage),
                                    (position, impl.position, viser_messages.SetPositionMessage)):
        if value is None:
            continue
        cast = tuple(map(float, value))
        if len(cast) != current.size:
            raise ValueError(f"Expected a vector of length {current.size}, but got {len(cast)} instead")
        if _close(cast, current):
            continue
        current[:] = cast
        queue(message(impl.name, cast))


def set_points(handle: viser.LineSegmentsHandle, points: np.ndarray) -> None:
    """`handle.points = points` without viser's per-assignment type-hint casting (~3x its cost): the same dtype
    (the shown array's), the same skip of unchanged points, the same message. A removed node is refused."""
    impl = getattr(handle, "_impl", None)
    current = getattr(getattr(impl, "props", None), "points", None)
    queue, assigned = getattr(handle, "_queue_update", None), getattr(handle, "_on_prop_assigned", None)
    if not (isinstance(current, np.ndarray) and callable(queue) and callable(assigned) and hasattr(impl, "removed")):
        raise ViserInternalsChanged("a line-segments handle has no _impl.props.points array, _impl.removed, "
                                    "_queue_update or _on_prop_assigned")
    if impl.removed:
        raise RuntimeError(f"Cannot assign to 'points' on a removed {type(handle).__name__}.")
    value = np.asarray(points).astype(current.dtype)  # a private copy, as viser's cast makes
    if np.array_equal(current, value):
        return
    if value.shape == current.shape:
        current[:] = value
    else:
        impl.props.points = value.copy()
    queue("points", value)
    assigned("points")
