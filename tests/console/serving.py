"""`cdm-console serve` as a subprocess: wait for its URL line, check the page answers, stop it with Ctrl-C."""

from __future__ import annotations

import re
import signal
import subprocess
import time
import urllib.request


def serve_and_stop(process: subprocess.Popen[str], url_pattern: str, timeout_s: float = 120.0) -> str:
    """Wait for `serving ... at URL` matching `url_pattern` (one group: the port), GET the page, SIGINT.

    Returns stderr; kills the process if anything fails on the way.
    """
    try:
        line = ""
        deadline = time.monotonic() + timeout_s
        while "serving" not in line:
            assert time.monotonic() < deadline and process.poll() is None, "serve did not start"
            line = process.stdout.readline() if process.stdout else ""
        match = re.search(url_pattern, line)
        assert match, line
        with urllib.request.urlopen(f"http://127.0.0.1:{match.group(1)}", timeout=30) as response:
            assert response.status == 200
        process.send_signal(signal.SIGINT)
        # communicate() drains both pipes while waiting: a full pipe must not hold the exit up.
        _, stderr = process.communicate(timeout=60)
        assert process.returncode == 0
        return stderr
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
