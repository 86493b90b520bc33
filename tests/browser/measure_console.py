"""Measure the console at 1×: scene and plot update rates, server CPU, slider → first-tick latency.

Not a test (nothing here asserts a time): run it by hand and paste its table into notes.

    .venv/bin/python -m tests.browser.measure_console [--seconds 10]

It measures the LIMS console three ways: with no tab open, with one Chromium tab (Debian's
chromium through Playwright, WebGL in SwiftShader), and the latency of a parameter change, both
from Python (as a browser message arrives) and from a key press on the τ_m slider in Chromium.
"""

from __future__ import annotations

import argparse
import statistics
import time

from cdm_console.bench.console import CHROMIUM, CHROMIUM_ARGS, VIEWPORT, sample
from cdm_console.console.app import ConsoleApp
from tests.browser.operator import open_console, open_tab, slider

COUNT_UPDATES = """() => {
  // Per animation frame: did the first uPlot chart's pixels change, did the gauge's number change?
  window.__raf = 0; window.__gauge = 0; window.__plot = 0;
  const chart = document.querySelector('.uplot canvas');
  const ctx = chart.getContext('2d');
  let lastPlot = -1, lastGauge = '';
  const frame = () => {
    window.__raf++;
    const px = ctx.getImageData(0, 0, chart.width, chart.height).data;
    let sum = 0;
    for (let i = 0; i < px.length; i += 16) sum = (sum * 31 + px[i]) % 1000000007;
    if (sum !== lastPlot) { window.__plot++; lastPlot = sum; }
    const gauge = document.querySelector('.cdm-gauge-value');
    const text = gauge ? gauge.textContent : '';
    if (text !== lastGauge) { window.__gauge++; lastGauge = text; }
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}"""


def latency_from_python(app: ConsoleApp, repeats: int = 20) -> list[float]:
    """Seconds from a tau_m value arriving at its widget to the first control tick that applies it."""
    assert app.tune.widgets is not None and app.runtime.sim is not None
    handle, sim = app.tune.widgets.handles["tau_m"], app.runtime.sim
    result = []
    for k in range(repeats):
        before = len(sim.param_changes())
        start = time.perf_counter()
        handle.value = 10.0 + 0.1 * (k % 2)
        while len(sim.param_changes()) == before:
            time.sleep(0.0002)
        result.append(time.perf_counter() - start)
        time.sleep(0.1)
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=10.0)
    args = parser.parse_args()
    app = ConsoleApp("lims_elbow", port=0).start()
    app.runtime.loop_at_end = True
    try:
        time.sleep(2.0)
        rows = {"no tab": sample(app, args.seconds)}
        python_latency = latency_from_python(app)
        from playwright.sync_api import sync_playwright

        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, headless=True)
            page = open_console(browser, app, VIEWPORT)
            time.sleep(3.0)
            page.evaluate(COUNT_UPDATES)
            start = time.perf_counter()
            rows["one Chromium tab"] = sample(app, args.seconds)
            wall = time.perf_counter() - start
            seen = page.evaluate("() => [window.__raf, window.__gauge, window.__plot]")
            browser_rates = [count / wall for count in seen]
            open_tab(page, "Tune")
            thumb = slider(page, "τ_m — joint-torque bound [N·m]")
            widgets = app.tune.widgets
            assert widgets is not None and app.runtime.sim is not None
            received: list[float] = []
            original = widgets._received

            def stamp(name, value, client, throttled):
                received.append(time.perf_counter())
                original(name, value, client, throttled)

            widgets._received = stamp
            queued: list[float] = []
            set_param = app.runtime.set_param

            def queue_stamp(*args, **kwargs):
                queued.append(time.perf_counter())
                return set_param(*args, **kwargs)

            app.runtime.set_param = queue_stamp
            # Message → first tick = (message → queued in the runtime) + (queued → the tick that applied it,
            # timed by the sim thread itself): this thread's own polling, starved on a loaded machine, adds nothing.
            key_latency, queued_latency = [], []
            for _ in range(16):
                before = len(app.runtime.sim.param_changes())
                received.clear()
                queued.clear()
                thumb.press("ArrowRight")
                while len(app.runtime.sim.param_changes()) == before:
                    time.sleep(0.0005)
                queued_latency.append(app.runtime.status().last_latency_s or 0.0)
                key_latency.append(queued[0] - received[0] + queued_latency[-1])
                time.sleep(0.3)
            browser.close()
    finally:
        app.stop()
    print(f"{'':18} {'scene Hz':>9} {'plots Hz':>9} {'server CPU':>11} {'speed':>6} {'tick µs':>8}")
    for name, row in rows.items():
        print(f"{name:18} {row['scene_hz']:9.1f} {row['plot_hz']:9.1f} {row['server_cpu_pct']:10.0f}% "
              f"{row['achieved_speed']:6.2f} {row['tick_us']:8.0f}")
    print(f"in Chromium (SwiftShader): {browser_rates[0]:.1f} animation frames/s, gauge number changed "
          f"{browser_rates[1]:.1f}/s, θ chart pixels changed {browser_rates[2]:.1f}/s")
    print(f"tau_m value arrives → first tick using it: median {1e3 * statistics.median(python_latency):.0f} ms, "
          f"max {1e3 * max(python_latency):.0f} ms")
    print(f"slider key press in Chromium, value received → first tick: median "
          f"{1e3 * statistics.median(key_latency):.0f} ms, max {1e3 * max(key_latency):.0f} ms "
          f"(of which queued in the runtime → first tick: median {1e3 * statistics.median(queued_latency):.0f} ms)")
    print(f"runtime's own set_param → first tick: {1e3 * (app.runtime.status().last_latency_s or 0):.1f} ms")


if __name__ == "__main__":
    main()
