"""What a new operator does with the page, as small Playwright helpers (locators, clicks, drags)."""

from __future__ import annotations

import io
import re
import time
from collections.abc import Callable

import numpy as np
import viser
from PIL import Image
from playwright.sync_api import Locator, Page

from cdm_console.bench.console import open_console as open_console  # re-exported: the tests open tabs with it
from cdm_console.console.app import ConsoleApp


def clear_notifications(page: Page) -> None:
    """Close the notifications on screen (e.g. the browser's 'software WebGL' notice) before a screenshot."""
    for button in page.locator(".mantine-Notification-closeButton").all():
        button.click()
    deadline = time.monotonic() + 30
    while page.locator(".mantine-Notification-root").count():  # gone, not fading out in the screenshot
        assert time.monotonic() < deadline, "a notification stayed on screen"
        time.sleep(0.05)


def ran_on(app: ConsoleApp, seconds: float) -> Callable[[], bool]:
    """A condition: the run has stepped `seconds` of sim time from now on, counted in ticks (a run that reaches
    its end and starts over meanwhile counts, where its t would go back)."""
    runtime = app.runtime
    assert runtime.sim is not None
    ticks, needed = runtime.status().ticks, round(seconds / runtime.sim.control_dt)
    return lambda: runtime.status().ticks > ticks + needed


def client_of(app: ConsoleApp, page_index: int = -1) -> viser.ClientHandle:
    """The server's handle of a connected tab (by order of connection)."""
    assert app.server is not None
    clients = app.server.get_clients()
    return clients[sorted(clients)[page_index]]


def canvas_pixels(page: Page) -> np.ndarray:
    """The 3D view as an (H, W, 3) uint8 array.

    The page's pixels inside the canvas's box: an element screenshot first waits for the element to
    stand still over two animation frames, which a loaded machine once failed to see within 300 ms.
    """
    box = page.locator("canvas[data-engine]").bounding_box(timeout=30_000)
    assert box is not None, "the 3D view is not shown"
    png = page.screenshot(clip=box)
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def changed_fraction(before: np.ndarray, after: np.ndarray) -> float:
    """The fraction of the 3D view's pixels that changed clearly between two captures."""
    return float((np.abs(before.astype(int) - after.astype(int)).sum(axis=2) > 40).mean())


def view_when(page: Page, condition: Callable[[np.ndarray], bool], timeout_s: float = 60.0) -> np.ndarray:
    """The 3D view once `condition(pixels)` holds: the software renderer may draw a change seconds late."""
    deadline = time.monotonic() + timeout_s
    while not condition(pixels := canvas_pixels(page)):
        assert time.monotonic() < deadline, "the 3D view never showed what was expected"
        time.sleep(0.1)
    return pixels


def open_tab(page: Page, name: str) -> None:
    """Click one of the control panel's tabs."""
    page.get_by_role("tab", name=name).click()


def widget_id(page: Page, label: str) -> str:
    """The DOM id of the input a label belongs to (viser labels point at their input)."""
    node = page.locator("label").filter(has_text=re.compile(f"^{re.escape(label)}$")).first
    node.wait_for(timeout=10_000)
    value = node.get_attribute("for")
    assert value, f"label {label!r} has no input"
    return value


def slider(page: Page, label: str) -> Locator:
    """The thumb of a slider labelled e.g. 'τ_m — joint-torque bound [N·m]' (its number box is hidden)."""
    return page.locator(f'[id="{widget_id(page, label)}"] [role=slider]')


def shown_value(thumb: Locator) -> str:
    """The value a slider shows on its thumb (what the page draws there, not the server's)."""
    return thumb.evaluate("e => getComputedStyle(e, '::after').content.replace(/^\"|\"$/g, '')")


def type_value(page: Page, label: str, text: str) -> None:
    """Type `text` for the parameter labelled `label` in the Tune tab's "Type a value" and press Enter."""
    choose(page, "Type for", label)
    box = text_box(page, "Typed value")
    box.fill(text)
    box.press("Enter")


def text_box(page: Page, label: str) -> Locator:
    """The text input of a labelled text field (viser's label points at the field, not at its input)."""
    uid = widget_id(page, label)
    return page.locator(f'label[for="{uid}"]').locator("xpath=../../..").locator("input")


def choose(page: Page, label: str, option: str) -> None:
    """Pick an option of a dropdown."""
    page.locator(f'[id="{widget_id(page, label)}"]').click()
    page.get_by_role("option", name=option, exact=True).click()


def project(camera: viser.CameraHandle, point_world: np.ndarray, width: float, height: float) -> tuple[float, float]:
    """Pixel (x, y) in a `width` × `height` canvas of a world point, seen by the tab's camera (OpenCV axes).

    The canvas size is the page's (CSS pixels): the camera's own image size is the render buffer's,
    which viser shrinks when the browser renders slowly.
    """
    rotation = viser.transforms.SO3(np.asarray(camera.wxyz)).as_matrix()
    p = rotation.T @ (np.asarray(point_world) - np.asarray(camera.position))
    focal = 0.5 * height / np.tan(0.5 * camera.fov)
    return 0.5 * width + focal * p[0] / p[2], 0.5 * height + focal * p[1] / p[2]


def shown_time(page: Page) -> float:
    """The sim time the page's run clock shows."""
    text = page.get_by_text(re.compile(r"^t = [0-9.]+ s /")).first.inner_text()
    match = re.match(r"t = ([0-9.]+) s", text)
    assert match, text
    return float(match.group(1))


def caught_up(page: Page, app: ConsoleApp, tolerance_s: float = 0.5, timeout_s: float = 60.0) -> None:
    """Wait until the page shows the run as it is now (a loaded machine can leave a browser seconds behind)."""
    deadline = time.monotonic() + timeout_s
    while abs(shown_time(page) - app.runtime.status().t) > tolerance_s:
        assert time.monotonic() < deadline, "the page never caught up with the run"
        time.sleep(0.1)


def grab(page: Page, at: tuple[float, float], grabbed: Callable[[], bool], *, attempts: int = 3) -> None:
    """Press at `at` (page px) and nudge until the server reports the grab; a human retries a missed grab too."""
    for _ in range(attempts):
        page.mouse.move(*at)
        page.mouse.down()
        for k in range(1, 6):
            page.mouse.move(at[0], at[1] + 2 * k)
            time.sleep(0.05)
        deadline = time.monotonic() + 2.0
        while time.monotonic() < deadline:
            if grabbed():
                return
            time.sleep(0.05)
        page.mouse.up()
        time.sleep(0.5)
    raise AssertionError(f"could not grab the handle at {at} in {attempts} tries")


def pull(page: Page, at: tuple[float, float], offset: tuple[float, float], *, seconds: float) -> None:
    """With the button held (after `grab`), move smoothly from `at` by `offset` over `seconds`."""
    steps = max(2, int(seconds / 0.04))
    for k in range(1, steps + 1):
        page.mouse.move(at[0] + offset[0] * k / steps, at[1] + offset[1] * k / steps)
        time.sleep(seconds / steps)
