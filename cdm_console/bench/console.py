"""`cdm-console bench --console`: the console server's CPU at 1x with one browser tab, and its update rates.

Starts the LIMS console in this process (as `cdm-console serve` does, Experiment 1 looping), opens
one tab in Debian's headless Chromium through Playwright (flags of the project's design notes; WebGL
in SwiftShader), waits for it to connect, then measures over N seconds: this process's CPU time
(every server thread: simulation, scene and plot loops, websocket; the browser is another process),
the scene and plot update rates, the simulated speed, and the CPU seconds per simulated second
(which a loaded machine that cannot keep 1x inflates less). The target: at most 15 % of one core with
the scene kept at the console's render rate (40 Hz), to 3 %.
"""

from __future__ import annotations

import math
import resource
import time
from pathlib import Path
from typing import Any

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
VIEWPORT = {"width": 1280, "height": 760}
CPU_TARGET_PCT = 15.0


def cpu_seconds() -> float:
    """CPU time of this process (the server: sim thread, render loop, websocket), all threads."""
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def sample(app: Any, seconds: float) -> dict[str, float]:
    """Scene and plot rates, server CPU (% of one core), achieved speed and tick cost over `seconds`."""
    scene0, plot0 = app.scene.frames_drawn if app.scene else 0, app.charts.updates
    cpu0, wall0, ticks0 = cpu_seconds(), time.perf_counter(), app.runtime.status().ticks
    time.sleep(seconds)
    wall = time.perf_counter() - wall0
    status = app.runtime.status()
    return {
        "scene_hz": ((app.scene.frames_drawn if app.scene else 0) - scene0) / wall,
        "plot_hz": (app.charts.updates - plot0) / wall,
        "server_cpu_pct": 100.0 * (cpu_seconds() - cpu0) / wall,
        "achieved_speed": (status.ticks - ticks0) * app.runtime.sim.control_dt / wall,  # loops included
        "tick_us": status.tick_cost_us,
    }


#: How long a page action or the page's first connection may take before it counts as failed (s).
PAGE_WAIT_S = 120.0


def open_console(browser: Any, app: Any, viewport: dict[str, int]) -> Any:
    """A new tab on the console, once its 3D view is up and the server knows the tab."""
    before = set(app.server.get_clients()) if app.server else set()
    page = browser.new_page(viewport=viewport)
    # On a loaded 2-core machine a page rendering the 3D view and six live charts gets few animation frames,
    # and Playwright waits for two before it clicks: every action waits up to PAGE_WAIT_S, never failing early.
    page.set_default_timeout(PAGE_WAIT_S * 1000)
    page.goto(app.url)
    page.wait_for_selector("canvas[data-engine]")
    page.get_by_role("tab", name="Run").wait_for()
    deadline = time.monotonic() + PAGE_WAIT_S
    while app.server is not None and not set(app.server.get_clients()) - before:
        if time.monotonic() > deadline:
            raise TimeoutError("the page never connected")
        time.sleep(0.05)
    return page


def bench_console(seconds: float) -> int:
    """Print the server's CPU and rates with no tab and with one Chromium tab, and the target's verdict."""
    if not CHROMIUM.exists():
        print(f"bench --console needs Debian's chromium at {CHROMIUM} (apt-get install -y chromium)")
        return 2
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        print("bench --console needs the Playwright package (a test extra: pip install -e '.[test]')")
        return 2
    from cdm_console.console.app import ConsoleApp

    app = ConsoleApp("lims_elbow", port=0).start()
    app.runtime.loop_at_end = True
    rows: dict[str, dict[str, float]] = {}
    try:
        time.sleep(2.0)
        rows["no tab"] = sample(app, seconds)
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, headless=True)
            try:
                open_console(browser, app, VIEWPORT)
                time.sleep(3.0)
                rows["one Chromium tab"] = sample(app, seconds)
            finally:
                browser.close()
    finally:
        app.stop()
    print(f"console over {seconds:g} s: {'':10} {'scene Hz':>9} {'plots Hz':>9} {'server CPU':>11} {'speed':>6} "
          f"{'tick us':>8} {'CPU s/sim s':>12}")
    for name, row in rows.items():
        per_sim_s = row["server_cpu_pct"] / 100.0 / row["achieved_speed"] if row["achieved_speed"] else math.nan
        print(f"  {name:28} {row['scene_hz']:9.1f} {row['plot_hz']:9.1f} {row['server_cpu_pct']:10.1f}% "
              f"{row['achieved_speed']:6.2f} {row['tick_us']:8.0f} {per_sim_s:12.3f}")
    tab, render_hz = rows["one Chromium tab"], 1.0 / app._render_period_s
    met = tab["server_cpu_pct"] <= CPU_TARGET_PCT and tab["scene_hz"] >= 0.97 * render_hz
    print(f"target: server <= {CPU_TARGET_PCT:g} % of one core at 1x with one tab, scene at {render_hz:g} Hz: "
          f"{tab['server_cpu_pct']:.1f} % at {tab['scene_hz']:.1f} Hz: {'met' if met else 'NOT met'}")
    return 0
