"""Fixtures for the console's server-side tests: a runtime and a console on the pendulum test double."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator

import pytest

from cdm_console.console.app import ConsoleApp
from cdm_console.console.runtime import Runtime

from .fake_kit import KIT, PendulumKit
from .ws_client import watching


def wait_until(condition: Callable[[], object], timeout_s: float = 30.0) -> None:
    """Poll until `condition()` is truthy; fail (not hang) if it never becomes so."""
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError("condition not reached in time")
        time.sleep(0.01)


def load_kit(name: str) -> PendulumKit:
    """Kit loader for tests: the pendulum under two robot names (to test switching robots)."""
    if name == "pendulum":
        return KIT
    if name == "pendulum2":
        kit = PendulumKit()
        kit.name = "pendulum2"
        return kit
    raise ValueError(f"unknown robot {name!r}")


@pytest.fixture
def runtime() -> Iterator[Runtime]:
    """A paused runtime (no thread) on the pendulum's tracking experiment."""
    rt = Runtime(load_kit)
    rt.load("pendulum", "track", "bounded")
    rt.paused = True
    yield rt
    rt.stop()


@pytest.fixture
def app() -> Iterator[ConsoleApp]:
    """A running console on a free port, started paused so tests decide when time passes."""
    console = ConsoleApp("pendulum", port=0, kit_loader=load_kit, robots=["pendulum", "pendulum2"],
                         apply_interval_s=0.05, start_paused=True).start()
    yield console
    console.stop()


@pytest.fixture
def tab(app: ConsoleApp) -> Iterator[None]:
    """One tab open on `app`: what the console draws (scene, charts, gauges) is drawn only for open tabs."""
    with watching(app):
        yield
