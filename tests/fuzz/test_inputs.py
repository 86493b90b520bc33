"""Random `--set` values and random session names: each is accepted as declared or refused in one line.

Seeded, in-process: the values go through each robot's declarations as `run --set` hands them over
(and a sample through `cdm-console run` itself, refused before anything is simulated); the names
through the session store and `cdm-console sessions show`.
"""

from __future__ import annotations

import math
import random
import string
from pathlib import Path

import pytest

from cdm_console.cli import main
from cdm_console.params import ParamError, ParamSet
from cdm_console.registry import get_kit, robot_names
from cdm_console.sessions.store import RESERVED_NAMES, SessionError, is_safe_name, session_dir

from .conftest import SEED, assert_one_line

ODD_VALUES = ["", " ", "1_0", "0x10", "1e400", "-1e400", "nan", "inf", "-inf", "1e-400", "1.2.3", "--1", "+",
              "١٢", "true", "yes", "on", "None", "null", "[1]", "{}", "1,5", "1 5", "\x00", "ü", "1" * 400,
              "9" * 30, "-0", "0.0000001", "1e308", "-1e308", "1e-320"]


def _random_value(rng: random.Random) -> str:
    """Text a user or a script might pass: odd forms, random numbers, random junk."""
    roll = rng.random()
    if roll < 0.4:
        return rng.choice(ODD_VALUES)
    if roll < 0.8:
        return repr(rng.choice([-1, 1]) * 10 ** rng.uniform(-12, 12))
    return "".join(rng.choice(string.printable) for _ in range(rng.randint(1, 12)))


@pytest.mark.parametrize("robot", robot_names())
def test_random_set_values(robot: str) -> None:
    kit = get_kit(robot)
    declared = kit.declared_params(kit.default_experiment, kit.default_controller)
    names = [p.name for p in declared]
    rng = random.Random(f"{SEED}-{robot}")
    accepted = 0
    for _ in range(1500):
        name = rng.choice(names) if rng.random() < 0.9 else _random_value(rng)
        overrides = {name: _random_value(rng)}
        if rng.random() < 0.3:  # two at once: relations between them are checked together
            overrides[rng.choice(names)] = _random_value(rng)
        try:
            params = ParamSet.of(declared, overrides)
        except ParamError as exc:
            assert_one_line(str(exc))
            continue
        accepted += 1
        for key in overrides:
            value = params[key]
            assert not isinstance(value, float) or math.isfinite(value), (key, value)
            p = params.declaration(key)
            if p.kind in ("int", "float"):
                assert p.low <= value <= p.high, (key, value)
    assert accepted > 50  # the generator reaches valid values too, not only garbage


def test_run_refuses_bad_set_values_in_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    rng = random.Random(SEED)
    for robot in robot_names():
        kit = get_kit(robot)
        declared = kit.declared_params(kit.default_experiment, kit.default_controller)
        numbers = [p.name for p in declared if p.kind in ("int", "float")]
        for bad in ("1_0", "nan", "1e400", "abc", ""):
            name = rng.choice(numbers)
            assert main(["run", "--robot", robot, "--set", f"{name}={bad}"]) == 2, (robot, name, bad)
            captured = capsys.readouterr()
            assert "simulated" not in captured.out  # refused before anything ran
            assert_one_line(captured.err, name)


def _random_name(rng: random.Random) -> str:
    alphabet = string.ascii_letters + string.digits + "._-/\\ \n\r\t\x00:*?\"<>|~$`'ü€" + "." * 10
    if rng.random() < 0.2:
        return rng.choice(["calibrations", "calibrations\n", "..", ".", "a/../b", "a" * 64, "a" * 65, ""])
    return "".join(rng.choice(alphabet) for _ in range(rng.randint(1, 70)))


def test_random_session_names(tmp_path: Path) -> None:
    rng = random.Random(SEED)
    accepted = 0
    for _ in range(3000):
        name = _random_name(rng)
        try:
            path = session_dir(name, tmp_path)
        except SessionError as exc:
            assert_one_line(repr(str(exc)))  # the name may hold a newline: the message is still one line
            assert not is_safe_name(name) or name in RESERVED_NAMES
            continue
        accepted += 1
        assert is_safe_name(name) and name != "calibrations"
        assert path.parent == tmp_path and path.name == name and len(name) <= 64
    assert accepted > 100


def test_sessions_show_of_odd_names_is_one_line(sessions_root: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rng = random.Random(SEED)
    for _ in range(15):  # each is a whole CLI start: the store's checks are fuzzed in-process above
        name = _random_name(rng)
        assert main(["sessions", "show", name]) == 2
        captured = capsys.readouterr()
        assert captured.out == "" and "Traceback" not in captured.err
        assert captured.err.startswith("error: "), captured.err
