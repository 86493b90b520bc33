"""The Dask cluster a study runs on: a LocalCluster by default, an existing scheduler with `--scheduler`.

A LocalCluster has one single-threaded worker process per core. Before it starts, this process
builds the study's base run and takes a tick, so a cold numba cache is compiled once (here) and the
workers load it, or inherit it loaded when they are forked. Its workers leave Ctrl-C to this
process (`worker_setup`), and a Ctrl-C while it starts is held until it is up.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import signal
import threading
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager, suppress

import dask
from distributed import Client, LocalCluster

from cdm_console.studies.spec import StudyError, StudySpec

#: The Dask preload every LocalCluster worker runs as it starts (it leaves Ctrl-C to this process).
WORKER_SETUP = "cdm_console.studies.worker_setup"


def warm_up(spec: StudySpec) -> None:
    """Build the base run and take a tick in this process, so that a cold numba cache compiles once, here."""
    from cdm_console.registry import get_kit
    from cdm_console.sim.runner import first_ticks

    first_ticks(get_kit(spec.robot).build(spec.experiment, spec.controller, overrides=dict(spec.base),
                                          calibration=spec.calibration))


@contextmanager
def dask_client(scheduler: str | None = None, workers: int | None = None, warm: StudySpec | None = None, *,
                fork: bool = False) -> Iterator[Client]:
    """A client of `scheduler`, or of a LocalCluster of `workers` single-threaded processes (default: one a core).

    With `warm`, this process first builds that study's base run and takes a tick (`warm_up`): a
    cold numba cache compiles once, here. With `fork` (the command line, whose process does nothing
    else meanwhile) the workers are then forked from this process where the platform can, so they
    start with the kit and its compiled kernels loaded instead of importing and loading them (about a
    second of CPU each); the console, whose process runs a live run and a web server's threads,
    starts fresh ones.
    """
    if scheduler:
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError, ValueError) as exc:
            first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise StudyError(f"--scheduler {scheduler}: cannot reach a Dask scheduler ({first})") from None
        with client:
            yield client
        return
    n = workers or os.cpu_count() or 1
    if warm is not None:
        with suppress(Exception):  # a warm-up that fails costs nothing: each run reports its own failure as a row
            warm_up(warm)
    method = "fork" if fork and "fork" in multiprocessing.get_all_start_methods() else "spawn"
    # worker processes start slowly on a loaded machine: give their handshakes minutes, not seconds;
    # the cluster's own logs stay quiet (a cancelled task or a closing heartbeat is not the user's error)
    with dask.config.set({"distributed.comm.timeouts.connect": "180s", "distributed.comm.timeouts.tcp": "180s",
                          "distributed.worker.multiprocessing-method": method}), ExitStack() as stack:
        with _ctrl_c_deferred():  # a cluster interrupted half-built cannot close cleanly: let it finish starting
            cluster = stack.enter_context(LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                                       dashboard_address=":0", silence_logs=logging.CRITICAL,
                                                       preload=[WORKER_SETUP]))
            client = stack.enter_context(Client(cluster, timeout="180s"))
        yield client


@contextmanager
def _ctrl_c_deferred() -> Iterator[None]:
    """Hold a Ctrl-C that arrives inside the block and raise it (KeyboardInterrupt) once the block is done.

    Only the main thread receives signals; elsewhere (the console's study thread) this does nothing.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda number, _frame: caught.append(number))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
    if caught:
        raise KeyboardInterrupt
