"""The kernels compiled ahead of time (`cdm_console.aot`): a headless run uses them without numba and
gets the JIT kernels' results to the last bit; a stale build or other argument types fall back to
numba's JIT, saying so where the build is stale."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cdm_console import jit

_HEADLESS_RUNS = """
import contextlib, io, json, sys
from cdm_console import jit
from cdm_console.cli import main
runs = []
for robot in ("lims_elbow", "cdsm_3dof", "zylon_6dof"):
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["run", "--robot", robot, "--json"]) == 0
    runs.append({k: v for k, v in json.loads(out.getvalue()).items() if k != "wall_seconds"})
print(json.dumps({"compiled": jit.compiled_module() is not None, "runs": runs,
                  "heavy": sorted(m for m in ("numba", "llvmlite", "scipy") if m in sys.modules)}))
"""


def _python(code: str, **env: str) -> subprocess.CompletedProcess[str]:
    """`code` in a fresh interpreter from the repository root (the compiled-or-JIT choice is per process)."""
    environment = {k: v for k, v in os.environ.items() if k != jit.KERNELS_ENV} | env
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False,
                          cwd=jit.PACKAGE_DIR.parent, env=environment, timeout=240)


@pytest.fixture(scope="module")
def fresh_build() -> None:
    """The compiled module must be built wherever a C compiler is (the install builds it; missing means that
    build failed); a working tree whose kernel sources changed since its last build skips these tests with the
    line saying how to rebuild, except in CI, whose fresh install cannot be stale."""
    probe = _python("from cdm_console import jit; m = jit.compiled_module(); print(m is not None, jit.kernel_note())")
    fresh, note = probe.stdout.split(" ", 1)
    if fresh != "True":
        if shutil.which("cc") is None and shutil.which("gcc") is None:
            pytest.skip("no C compiler: the install could not build the compiled kernels")
        if os.environ.get("CI") or "stale" not in note:
            pytest.fail(note.strip())
        pytest.skip(note.strip())


@pytest.mark.slow
@pytest.mark.usefixtures("fresh_build")
def test_headless_runs_import_no_numba_and_match_the_jit_kernels_bit_for_bit() -> None:
    """`run --robot R --json` of every robot's default run (a golden case each) in one process with the
    compiled kernels and one with the JIT's: no numba, LLVM or scipy in the first, every metric exactly equal."""
    compiled = _python(_HEADLESS_RUNS)
    jitted = _python(_HEADLESS_RUNS, **{jit.KERNELS_ENV: "jit"})
    assert compiled.returncode == 0, compiled.stderr
    assert jitted.returncode == 0, jitted.stderr
    a, b = json.loads(compiled.stdout), json.loads(jitted.stdout)
    assert a["compiled"] and a["heavy"] == [], "a headless run with a fresh build must not import these"
    assert not b["compiled"] and "numba" in b["heavy"]
    assert a["runs"] == b["runs"]


@pytest.mark.usefixtures("fresh_build")
def test_a_stale_build_runs_the_jit_kernels_and_says_once_how_to_rebuild() -> None:
    """A build from other kernel sources (here: its stamp) is stale; the run says so in one line. (The sources'
    digest stays: it also stamps numba's caches, which a changed digest would recompile.)"""
    stale = _python("import sys\nfrom cdm_console import jit\njit.aot_stamp = lambda module: 'other sources'\n"
                    "from cdm_console.cli import main\nsys.exit(main(['run', '--robot', 'lims_elbow', '--json']))")
    assert stale.returncode == 0, stale.stderr
    assert json.loads(stale.stdout)["robot"] == "lims_elbow"
    lines = [line for line in stale.stderr.splitlines() if "compiled kernels" in line]
    assert len(lines) == 1 and "stale" in lines[0] and jit.REBUILD in lines[0], stale.stderr


@pytest.mark.usefixtures("fresh_build")
def test_arguments_of_an_undeclared_type_switch_the_process_to_the_jit_kernels() -> None:
    """The compiled twin reads its arguments unchecked; any other type goes to numba instead (same value)."""
    probe = _python(
        "import sys\nimport numpy as np\nfrom cdm_console import jit\n"
        "from cdm_console.model.lims import trig_series as ts\n"
        "a, b = np.array([0.5, 0.25, -0.125]), np.array([0.0, 0.75, 0.5])\n"
        "compiled = ts.series_value(a, b, 0.3)\nassert 'numba' not in sys.modules\n"
        "as_int = ts.series_value(np.array([1, 2, 3]), np.array([0, 1, 1]), 0.3)\n"
        "print(compiled, as_int, ts.series_value(a, b, 0.3), type(ts.series_value).__name__, 'numba' in sys.modules,\n"
        "      jit.switched_to_jit())")
    assert probe.returncode == 0, probe.stderr
    compiled, as_int, again, kind, numba, switched = probe.stdout.split()
    c1, s1, c2, s2 = np.cos(0.3), np.sin(0.3), np.cos(0.6), np.sin(0.6)
    assert float(compiled) == float(again) == pytest.approx(0.5 + 0.25 * c1 + 0.75 * s1 - 0.125 * c2 + 0.5 * s2,
                                                            rel=1e-15)
    assert float(as_int) == pytest.approx(1 + 2 * c1 + 3 * c2 + s1 + s2, rel=1e-15)
    assert kind == "CPUDispatcher" and numba == "True" and switched == "True"


def test_a_signature_spelling_the_run_time_check_does_not_know_is_refused() -> None:
    arity, checks = jit.argument_checks("Tuple((i8, f8))(f8[:], f8[:,:], UniTuple(f8, 3), i8, b1, f8)")
    assert arity == 6
    good = (np.zeros(2), np.zeros((2, 2)), (1.0, 2.0, 3.0), 4, True, 0.5)
    assert all(check(value) for check, value in zip(checks, good, strict=True))
    bad = ([0.0, 1.0], np.zeros(2), (1.0, 2.0), 4.0, 1, 1)
    assert not any(check(value) for check, value in zip(checks, bad, strict=True))
    assert not checks[0](np.zeros(2, dtype=np.int64)) and not checks[0](np.zeros(2, dtype=np.float32))
    with pytest.raises(TypeError, match="c8"):
        jit.argument_checks("f8(c8[:])")


def test_an_install_whose_kernel_build_fails_goes_on_without_the_compiled_module(tmp_path: Path) -> None:
    """setup.py's build_ext warns and leaves the module out (runs then use the JIT); here numba lacks pycc."""
    (tmp_path / "numba").mkdir()
    (tmp_path / "numba" / "__init__.py").write_text("")
    root = jit.PACKAGE_DIR.parent
    build = subprocess.run([sys.executable, "setup.py", "-q", "build_ext", "--build-lib", str(tmp_path / "lib"),
                            "--build-temp", str(tmp_path / "temp")], capture_output=True, text=True, check=False,
                           cwd=root, env=os.environ | {"PYTHONPATH": str(tmp_path)}, timeout=240)
    assert build.returncode == 0, build.stderr
    assert "the ahead-of-time kernels were not built (ModuleNotFoundError" in build.stderr + build.stdout
    assert not list((tmp_path / "lib").rglob("aot*"))
