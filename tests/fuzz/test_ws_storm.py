"""A websocket storm: thousands of random GUI messages, malformed ones among them, sent by a raw client
to a running console. The console must not stop, stall or corrupt the run: afterwards it still serves
a new client, its run thread still advances, and a normal run from the parameters it now holds
reproduces a headless run of the same parameters exactly.

Seeded (`SEED`): a failure replays the same storm. The console is the pendulum test double, so the
storm reaches every panel (run, tune, presets, sessions, status) in seconds.
"""

from __future__ import annotations

import math
import random
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import msgspec
import pytest
from console.conftest import load_kit, wait_until
from console.ws_client import hello, open_raw
from viser import _messages
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import ClientConnection

from cdm_console.console.app import ConsoleApp

from .conftest import SEED

MESSAGES = 3000
ODD = [math.nan, math.inf, -math.inf, 1e308, -1e308, 2**63, -2**63, -1, 0, "", "x" * 5000, None, [], [1, "a"], {"k": 1},
       True, False, "Play", "Reset", "Delete", "Load", "Step", "NaN", "1e308", "\x00", "../../etc"]


@pytest.fixture
def console(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[ConsoleApp]:
    """A running console on the pendulum, its sessions in a private folder."""
    monkeypatch.setenv("CDM_CONSOLE_SESSIONS", str(tmp_path / "sessions"))
    app = ConsoleApp("pendulum", port=0, kit_loader=load_kit, robots=["pendulum", "pendulum2"], apply_interval_s=0.05,
                     start_paused=False).start()
    yield app
    app.stop()


def _open(app: ConsoleApp) -> ClientConnection:
    """A raw websocket to the console, as a browser tab on its page opens it (same Origin)."""
    return open_raw(app.url, origin=app.url)


def _encode(message: Any) -> bytes:
    return msgspec.msgpack.encode(message.as_serializable_dict())


def _value(rng: random.Random, current: Any) -> Any:
    """A value a client might send for a widget: plausible for its type, or anything at all."""
    if rng.random() < 0.5:
        return rng.choice(ODD)
    if isinstance(current, bool):
        return rng.random() < 0.5
    if isinstance(current, (int, float)):
        return current * rng.uniform(-3, 3) + rng.uniform(-1, 1)
    if isinstance(current, tuple):
        return [rng.uniform(-1e3, 1e3) for _ in current]
    return "".join(rng.choice("abc_-./ 01\n") for _ in range(rng.randint(0, 12)))


def _storm(rng: random.Random, handles: dict[str, Any]) -> Iterator[tuple[bytes, bool]]:
    """(message, malformed): widget updates (most), unknown ids, camera and drag messages with odd
    numbers; malformed: random bytes and well-formed msgpack of the wrong shape."""
    ids = sorted(handles)
    for _ in range(MESSAGES):
        roll = rng.random()
        if roll < 0.6 and ids:
            handle_id = rng.choice(ids)
            message = _messages.GuiUpdateMessage(handle_id, {"value": _value(rng, handles[handle_id].value)})
            yield _encode(message), False
        elif roll < 0.65:
            yield _encode(_messages.GuiUpdateMessage(str(uuid.UUID(int=rng.getrandbits(128))), {"value": 1})), False
        elif roll < 0.75:
            x = rng.choice([math.nan, math.inf, 1e308, rng.uniform(-5, 5)])
            yield _encode(_messages.ViewerCameraMessage(
                wxyz=(1.0, 0.0, 0.0, x), position=(x, 0.0, 1.0), fov=x, near=0.01, far=100.0, image_height=480,
                image_width=640, look_at=(0.0, x, 0.0), up_direction=(0.0, 0.0, 1.0))), False
        elif roll < 0.85:
            x = rng.choice([math.nan, math.inf, 1e308, rng.uniform(-2, 2)])
            yield msgspec.msgpack.encode({"type": "TransformControlsUpdateMessage", "name": rng.choice(
                ["/drag", "/tip", "/robot", "/x"]), "wxyz": [1.0, 0.0, 0.0, 0.0], "position": [x, 0.0, x]}), False
        elif roll < 0.93:
            yield rng.randbytes(rng.randint(0, 64)), True
        else:
            yield msgspec.msgpack.encode(rng.choice([
                {"type": "GuiUpdateMessage", "uuid": 5, "updates": "x"},
                {"type": "GuiUpdateMessage", "uuid": rng.choice(ids) if ids else "", "updates": {"nope": 1}},
                {"type": "NoSuchMessage"}, {"no": "type"}, [1, 2, 3], "text",
                {"type": "SceneNodeClickMessage", "name": "/robot", "instance_index": None, "ray_origin": [0, 0],
                 "ray_direction": None, "screen_pos": []},
            ])), True


def _send_storm(app: ConsoleApp, rng: random.Random, burst: int = 100) -> tuple[int, int]:
    """Send the storm in bursts on fresh sockets: a burst's well-formed messages, then its malformed ones
    (viser drops the socket at the first it cannot decode). Where the server drops a socket before a
    burst is through, the rest of the burst goes on a new one, so the whole storm is always sent
    (the counts do not depend on timing). Returns (well-formed, malformed) sent."""
    handles = dict(app.server.gui._gui_input_handle_from_uuid)  # viser's registry of input widgets by id
    messages = list(_storm(rng, handles))
    sent = [0, 0]
    for start in range(0, len(messages), burst):
        pending = sorted(messages[start:start + burst], key=lambda item: item[1])  # stable: malformed last
        while pending:
            with _open(app) as connection:
                try:
                    while pending:
                        payload, malformed = pending[0]
                        connection.send(payload)
                        pending.pop(0)
                        sent[malformed] += 1
                except ConnectionClosed:
                    pending.pop(0)  # refused by a closed socket: it goes unsent, the rest on a new socket
    return sent[0], sent[1]


def _sim_time(app: ConsoleApp) -> float:
    with app.runtime.lock:
        return app.runtime.sim.t if app.runtime.sim is not None else -1.0


def _default_run_metrics(kit: Any) -> dict[str, Any]:
    sim = kit.build(kit.default_experiment, kit.default_controller)
    for _ in range(round(sim.duration_s / sim.control_dt)):
        sim.step()
    return sim.metrics()


def test_a_storm_cannot_stop_stall_or_corrupt_the_run(console: ConsoleApp, capfd: pytest.CaptureFixture[str]) -> None:
    runtime = console.runtime
    with runtime.lock:
        kit = runtime.kit
    before = _default_run_metrics(kit)
    well_formed, malformed = _send_storm(console, random.Random(SEED))
    assert well_formed > 2000 and malformed > 200
    # still serving: a new client connects and the server answers it
    with _open(console) as fresh:
        hello(fresh)
        assert fresh.recv(timeout=30)
    # the run still advances: reset it and let it go
    runtime.request_drag(None)
    runtime.reset()
    runtime.resume()
    wait_until(lambda: _sim_time(console) > 0.2 or runtime.finished)
    # nothing shared was corrupted: a normal run reproduces the metrics of the run before the storm exactly
    assert _default_run_metrics(kit) == before
    # viser reports what it cannot decode or cast (its own frames); the console's callbacks must report
    # their refusals on the notice line, never raise into the log
    ours = [line.strip() for line in capfd.readouterr().err.splitlines()
            if line.strip().startswith("File") and "cdm_console" in line]
    assert not ours, (f"{len(ours)} traceback frames of console callbacks in the server log, e.g. {ours[0]}"
                      if ours else "")
