"""Fixtures for the browser tests: one LIMS console and one headless Chromium for the whole module.

Chromium is Debian's /usr/bin/chromium driven by the Playwright package (never `playwright
install`); flags as in DESIGN.md §8. WebGL renders through SwiftShader.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest
from playwright.sync_api import Browser, Page

from cdm_console.bench.console import CHROMIUM, CHROMIUM_ARGS, VIEWPORT
from cdm_console.console.app import ConsoleApp

from .operator import open_console


@pytest.fixture(scope="module")
def console() -> Iterator[ConsoleApp]:
    """The console as `cdm-console serve` starts it (LIMS elbow, Experiment 1, proposed), on a free port."""
    app = ConsoleApp("lims_elbow", port=0).start()
    yield app
    app.stop()


@pytest.fixture(scope="module")
def browser():
    """A headless Chromium (skipped where Debian's chromium is not installed)."""
    if not CHROMIUM.exists():
        pytest.skip("Debian's chromium is not installed (apt-get install -y chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        instance = playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, headless=True)
        yield instance
        instance.close()


@pytest.fixture(scope="module")
def screenshots(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Where the tests' screenshots go; set CDM_CONSOLE_SCREENSHOTS=static to refresh the README's."""
    return Path(os.environ.get("CDM_CONSOLE_SCREENSHOTS") or tmp_path_factory.mktemp("screenshots"))


@pytest.fixture
def page(console: ConsoleApp, browser: Browser) -> Iterator[Page]:
    """One browser tab on the module's console, closed after the test."""
    tab = open_console(browser, console, VIEWPORT)
    yield tab
    tab.close()
