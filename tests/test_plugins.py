"""Broken plug-ins are reported in one line each, naming the plug-in and the problem; everything else starts.

The plug-ins are installed the way pip leaves them, as a `*.dist-info` with `entry_points.txt`
beside their modules in a folder on PYTHONPATH, and the commands run in a fresh interpreter.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ENTRY_POINTS = """\
[cdm_console.kits]
ghost_robot = no_such_module_for_cdm_tests:KIT
lims_elbow = broken_cdm_plugin:KIT
not_a_kit = broken_cdm_plugin:NOT_A_KIT

[cdm_console.controllers]
pid = broken_cdm_plugin:PID_TWIN
too_stiff = broken_cdm_plugin:TOO_STIFF
wrong_robot = broken_cdm_plugin:WRONG_ROBOT
"""

MODULE = '''
from cdm_console.api import ControllerPlugin, Param

KIT = object()
NOT_A_KIT = object()
GAIN = (Param("gain", 1.0, "", 0.0, 10.0, 0.1, "a gain"),)
PID_TWIN = ControllerPlugin("lims_elbow", "pid", object, GAIN)
TOO_STIFF = ControllerPlugin("lims_elbow", "too_stiff", object, GAIN, presets={"gain": 99.0})
WRONG_ROBOT = ControllerPlugin("no_such_robot", "wrong_robot", object, GAIN)
'''

#: One line per broken plug-in: (name, words of the problem).
EXPECTED = {
    "ghost_robot": "cannot be loaded: ModuleNotFoundError",
    "lims_elbow": "robot name 'lims_elbow' is already taken",
    "not_a_kit": "invalid kit: not a robot kit: missing name",
    "pid": "lims_elbow already has a controller 'pid'",
    "too_stiff": "gain = 99 is out of range [0, 10]",
    "wrong_robot": "unknown robot 'no_such_robot'",
}


@pytest.fixture(scope="module")
def plugin_env(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    """Environment whose PYTHONPATH holds the installed broken plug-ins."""
    site = tmp_path_factory.mktemp("plugins")
    info = site / "broken_cdm_plugin-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: broken-cdm-plugin\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(ENTRY_POINTS)
    (site / "broken_cdm_plugin.py").write_text(MODULE)
    return {**os.environ, "PYTHONPATH": os.pathsep.join(filter(None, [str(site), os.environ.get("PYTHONPATH")]))}


def _problem_lines(stderr: str) -> dict[str, str]:
    lines = [line for line in stderr.splitlines() if line.startswith("cdm-console: plug-in ")]
    return {line.split("'")[1]: line for line in lines}


def test_each_broken_plugin_is_one_line_and_the_run_goes_on(plugin_env: dict[str, str]) -> None:
    done = subprocess.run([sys.executable, "-m", "cdm_console.cli", "params", "--robot", "cdsm_3dof", "--json"],
                          capture_output=True, text=True, env=plugin_env, timeout=120)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)  # the command itself ran
    found = _problem_lines(done.stderr)
    assert found.keys() == EXPECTED.keys(), done.stderr
    for name, words in EXPECTED.items():
        assert words in found[name], found[name]
    assert "Traceback" not in done.stderr
    assert len(done.stderr.strip().splitlines()) == len(EXPECTED)


@pytest.mark.parametrize(("robot", "reported"), [("lims_elbow", {"pid", "too_stiff"}), ("cdsm_3dof", set())])
def test_a_headless_run_reports_the_plugins_its_robot_loads(plugin_env: dict[str, str], robot: str,
                                                            reported: set[str]) -> None:
    """`run` loads only its robot's plug-ins (a study starts thousands of runs); `params` above checks them all."""
    done = subprocess.run([sys.executable, "-m", "cdm_console.cli", "run", "--robot", robot, "--json",
                           "--set", "arc_duration=1" if robot == "cdsm_3dof" else "ramp_time_s=1"],
                          capture_output=True, text=True, env=plugin_env, timeout=300)
    assert done.returncode == 0, done.stderr
    found = _problem_lines(done.stderr)
    assert found.keys() == reported, done.stderr
    for name in reported:
        assert EXPECTED[name] in found[name]
    assert "Traceback" not in done.stderr


def test_a_broken_robot_asked_for_by_name_is_refused_in_one_line(plugin_env: dict[str, str]) -> None:
    done = subprocess.run([sys.executable, "-m", "cdm_console.cli", "run", "--robot", "ghost_robot"],
                          capture_output=True, text=True, env=plugin_env, timeout=120)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.splitlines()[-1].startswith("cdm-console: error: robot 'ghost_robot' is a broken plug-in: "
                                                   "plug-in 'ghost_robot'")


def test_help_imports_no_plugin(plugin_env: dict[str, str]) -> None:
    """Command-line choices come from the plug-ins' metadata: `--help` runs no plug-in code."""
    script = ("import sys; from cdm_console.cli import build_parser; build_parser(); "
              "print('broken_cdm_plugin' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=plugin_env, timeout=120)
    assert done.stdout.strip() == "False", done.stderr


def test_the_console_starts_with_every_shipped_robot_and_controller(plugin_env: dict[str, str]) -> None:
    script = textwrap.dedent("""
        import json
        from cdm_console.console.app import ConsoleApp
        from cdm_console.registry import KITS, check_plugins, get_kit
        app = ConsoleApp(port=0, start_paused=True).start()
        try:
            print(json.dumps({"robots": list(app.run_panel.robot.options), "problems": check_plugins(),
                              "controllers": list(get_kit("lims_elbow").controllers), "shipped": sorted(KITS)}))
        finally:
            app.stop()
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=plugin_env,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    result = json.loads(next(line for line in done.stdout.splitlines() if line.startswith("{")))
    assert result["robots"][:len(result["shipped"])] == result["shipped"]  # every shipped robot first
    assert not {"ghost_robot", "not_a_kit"} & set(result["robots"]) and result["robots"].count("lims_elbow") == 1
    assert result["controllers"][:3] == ["proposed", "pid", "kinematics"]
    assert not {"pid", "too_stiff", "wrong_robot"} & set(result["controllers"][3:])
    assert len(result["problems"]) == len(EXPECTED)


def test_the_examples_import_nothing_private() -> None:
    """A plug-in sees only `cdm_console.api`, so a change to any other module cannot break it."""
    root = Path(__file__).resolve().parents[1] / "examples"
    imports = [(path.name, line.strip()) for path in root.glob("*/**/*.py")
               for line in path.read_text(encoding="utf-8").splitlines()
               if line.lstrip().startswith(("from cdm_console", "import cdm_console"))]
    assert imports and all(line.startswith("from cdm_console.api import") for _, line in imports), imports
