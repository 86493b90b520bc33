"""A built wheel works on its own: installed (not editable) in a fresh venv, run from /tmp, data inside the package.

The fresh venv gets only the wheel; its dependencies are borrowed from the test's own environment
through a `.pth` file (nothing is downloaded), and the wheel's `cdm_console` comes first on the path.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import sys
import sysconfig
import time
import urllib.request
from pathlib import Path

import pytest

from cdm_console import jit

ROOT = Path(__file__).resolve().parents[2]
#: What a build needs from the checkout.
SOURCES = ("cdm_console", "robots", "static", "pyproject.toml", "setup.py", "README.md")


@pytest.fixture(scope="module")
def venv(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A fresh venv holding the freshly built wheel; returns its bin/ folder."""
    base = tmp_path_factory.mktemp("wheel")
    src = base / "src"
    for name in SOURCES:
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        else:
            shutil.copy2(source, src / name)
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "-q"]
    # The kernels compiled ahead of time are tested on the install (tests/test_aot.py); this wheel is about the
    # package's data, so it leaves them out (minutes of LLVM on a loaded machine) and runs on numba's JIT.
    subprocess.run([*pip, "wheel", "--no-deps", "--no-build-isolation", "--no-index", "-w", base / "dist", src],
                   check=True, timeout=300, env=os.environ | {jit.KERNELS_ENV: "jit"})
    (wheel,) = (base / "dist").glob("cdm_console-*.whl")
    env = base / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", env], check=True, timeout=60)
    python = env / "bin" / "python"
    subprocess.run([*pip, "--python", python, "install", "--no-deps", "--no-index", wheel], check=True, timeout=120)
    site = subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()
    deps = sysconfig.get_paths()["purelib"]
    Path(site, "_test_dependencies.pth").write_text(f"import site; site.addsitedir({deps!r})\n")
    return env / "bin"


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


def _env(tmp_path: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("CDM_CONSOLE_SESSIONS", "PYTHONPATH")}
    env["XDG_DATA_HOME"] = str(tmp_path / "data")
    env[jit.KERNELS_ENV] = "jit"  # the wheel was built without the compiled kernels (see `venv`)
    return env


def test_version_help_and_a_headless_run_from_tmp(venv: Path, tmp_path: Path) -> None:
    env = _env(tmp_path)
    version = subprocess.run([venv / "cdm-console", "--version"], capture_output=True, text=True, check=True,
                             cwd=tmp_path, env=env)
    from cdm_console import __version__

    assert version.stdout.strip() == f"cdm-console {__version__}"
    where = subprocess.run([venv / "python", "-c", "import cdm_console.resources as r; print(r.ROBOTS_DIR)"],
                           capture_output=True, text=True, check=True, cwd=tmp_path, env=env).stdout.strip()
    assert Path(where).is_relative_to(venv.parent) and Path(where, "lims_elbow", "robot.yaml").is_file()
    sessions = tmp_path / "data" / "cdm-console" / "sessions"
    help_text = subprocess.run([venv / "cdm-console", "--help"], capture_output=True, text=True, check=True,
                               cwd=tmp_path, env=env).stdout
    assert "CDM_CONSOLE_SESSIONS" in help_text and str(sessions) in help_text.replace("\n", "")
    run = subprocess.run([venv / "cdm-console", "run", "--experiment", "exp4", "--set", "tau_m=5", "--save", "w"],
                         capture_output=True, text=True, cwd=tmp_path, env=env, timeout=300)
    assert run.returncode == 0, run.stderr
    assert "lims_elbow / exp4 / proposed" in run.stdout and "tau_hat_max_nm" in run.stdout
    assert (sessions / "w" / "session.yaml").is_file()  # not a checkout: the user's data directory


def test_serve_from_tmp(venv: Path, tmp_path: Path) -> None:
    process = subprocess.Popen([venv / "cdm-console", "serve", "--port", "0"], cwd=tmp_path, env=_env(tmp_path),
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    serve_and_stop(process, r"serving lims_elbow at http://127\.0\.0\.1:(\d+)")
