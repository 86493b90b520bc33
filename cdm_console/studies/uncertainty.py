"""Each robot's declared uncertainty (`robots/<robot>/uncertainty.yaml`): what a Monte-Carlo draw varies.

The file names declared parameters and the distribution each is drawn from, in the parameter's
declared unit, with its source; `set` holds values every draw uses (e.g. switching the plant's own
Table-1 cable draw on). Draw `i` of a study with seed `s` uses its own generator seeded by (s, i),
so a draw's values do not depend on which worker runs it or in which order draws are made.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from cdm_console.registry import ROBOTS_DIR
from cdm_console.studies.spec import StudyError

FILE_NAME = "uncertainty.yaml"
#: Distribution -> its numbers. `*_about_default` draw within `fraction` of the parameter's default
#: (uniform: default x (1 +- fraction); normal: std = fraction x default), so no robot number is re-typed.
DISTRIBUTIONS = {"uniform": ("low", "high"), "normal": ("mean", "std"), "uniform_about_default": ("fraction",),
                 "normal_about_default": ("fraction",), "seed": ()}


@dataclass(frozen=True)
class Uncertain:
    """One drawn parameter."""

    name: str
    distribution: str
    args: tuple[float, ...]
    source: str

    def draw(self, rng: np.random.Generator, default: float) -> Any:
        """One value, in the declared unit (`default`: the parameter's default, for `*_about_default`)."""
        if self.distribution == "uniform":
            return float(rng.uniform(*self.args))
        if self.distribution == "normal":
            return float(rng.normal(*self.args))
        if self.distribution == "uniform_about_default":
            return float(default * (1.0 + rng.uniform(-self.args[0], self.args[0])))
        if self.distribution == "normal_about_default":
            return float(rng.normal(default, abs(default) * self.args[0]))
        return int(rng.integers(0, 2**31 - 1))


@dataclass(frozen=True)
class Uncertainty:
    """A robot's declared uncertainty."""

    path: Path
    source: str
    fixed: dict[str, Any]
    drawn: tuple[Uncertain, ...]

    def draw(self, seed: int, index: int, defaults: dict[str, Any]) -> dict[str, Any]:
        """Parameter values of draw `index` (fixed values included); `defaults`: the base run's values."""
        rng = np.random.default_rng([seed, index])
        return {**self.fixed, **{u.name: u.draw(rng, defaults.get(u.name, 0.0)) for u in self.drawn}}


def uncertainty_path(kit: Any) -> Path:
    """Where the kit's uncertainty file lives: beside its robot file."""
    robot_file = getattr(kit, "robot_file", None)
    folder = Path(robot_file).parent if robot_file else ROBOTS_DIR / kit.name
    return folder / FILE_NAME


def load_uncertainty(kit: Any) -> Uncertainty:
    """The kit's declared uncertainty, or StudyError naming the file and field."""
    path = uncertainty_path(kit)
    if not path.is_file():
        raise StudyError(f"{path}: {kit.name} declares no uncertainty, so it has no Monte-Carlo draws")
    data = yaml.safe_load(path.read_text()) or {}
    if not isinstance(data, dict) or set(data) - {"source", "set", "draw"} or not isinstance(data.get("draw"), dict):
        raise StudyError(f"{path}: expected the fields source, set and draw (a mapping of parameter -> distribution)")
    drawn = []
    for name, entry in data["draw"].items():
        where = f"{path}: draw.{name}"
        if not isinstance(entry, dict) or entry.get("distribution") not in DISTRIBUTIONS or "source" not in entry:
            raise StudyError(f"{where}: expected distribution (one of {', '.join(DISTRIBUTIONS)}) and source")
        keys = DISTRIBUTIONS[entry["distribution"]]
        extra = sorted(set(entry) - {"distribution", "source", *keys})
        if extra or any(not isinstance(entry.get(k), (int, float)) for k in keys):
            raise StudyError(f"{where}: {entry['distribution']} expects numbers {', '.join(keys) or '(none)'}")
        drawn.append(Uncertain(str(name), entry["distribution"], tuple(float(entry[k]) for k in keys),
                               str(entry["source"])))
    return Uncertainty(path, str(data.get("source", "")), dict(data.get("set") or {}), tuple(drawn))
