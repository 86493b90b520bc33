"""`cdm-console serve` as an operator starts it: prints where to look (the token links), stops on Ctrl-C."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.request

import pytest


def test_serve_off_loopback_needs_the_token_prints_it_once_and_stops_on_ctrl_c() -> None:
    env = {**os.environ, "CDM_CONSOLE_TOKEN": "operator-secret-from-env"}
    process = subprocess.Popen(
        [sys.executable, "-m", "cdm_console.cli", "serve", "--host", "0.0.0.0", "--port", "0"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
    )
    try:
        lines: list[str] = []
        deadline = time.monotonic() + 60
        while not any("observer link" in line for line in lines):
            assert time.monotonic() < deadline and process.poll() is None, "serve did not start"
            lines.append(process.stdout.readline() if process.stdout else "")
        printed = "".join(lines)
        port = re.search(r"serving lims_elbow at http://0\.0\.0\.0:(\d+)", printed).group(1)
        assert f":{port}/?token=operator-secret-from-env" in printed
        observer = re.search(r"observer link: \S+\?token=(\S+)", printed).group(1)
        with pytest.raises(urllib.error.HTTPError) as refused:
            urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=10)
        assert refused.value.code == 403
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/?token=operator-secret-from-env", timeout=10) as page:
            assert page.status == 200
        process.send_signal(signal.SIGINT)
        # communicate() drains both pipes while waiting: a full pipe must not hold the exit up.
        rest, log = process.communicate(timeout=60)
        assert process.returncode == 0
        assert "every connection needs a token" in log
        for token in ("operator-secret-from-env", observer):
            assert (printed + rest + log).count(token) == 1, "a token appeared outside its printed link"
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
