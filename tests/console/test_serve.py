"""`cdm-console serve` as an operator starts it: prints where to look, warns off loopback, stops on Ctrl-C."""

from __future__ import annotations

import subprocess
import sys

from .serving import serve_and_stop


def test_serve_prints_the_url_warns_off_loopback_and_stops_on_ctrl_c() -> None:
    process = subprocess.Popen(
        [sys.executable, "-m", "cdm_console.cli", "serve", "--host", "0.0.0.0", "--port", "0"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    warning = serve_and_stop(process, r"serving lims_elbow at http://0\.0\.0\.0:(\d+)")
    assert "WARNING: listening on 0.0.0.0" in warning
