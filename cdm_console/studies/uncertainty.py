"""Each robot's declared uncertainty (`robots/<robot>/uncertainty.yaml`): what a Monte-Carlo draw varies.

The file names declared parameters and the distribution each is drawn from, in the parameter's
declared unit, with its source; `set` holds values every draw uses (e.g. switching the plant's own
Table-1 cable draw on). Draw `i` of a study with seed `s` uses its own generator seeded by (s, i),
so a draw's values do not depend on which worker runs it or in which order draws are made.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import Field, model_validator

from cdm_console.model.robot_file import load_yaml
from cdm_console.model.robot_schema import ParamValue, Section, relation, validate
from cdm_console.registry import ROBOTS_DIR
from cdm_console.studies.spec import StudyError

FILE_NAME = "uncertainty.yaml"
#: Distribution -> its numbers. `*_about_default` draw within `fraction` of the parameter's default
#: (uniform: default x (1 +- fraction); normal: std = fraction x default), so no robot number is re-typed.
DISTRIBUTIONS = {"uniform": ("low", "high"), "normal": ("mean", "std"), "uniform_about_default": ("fraction",),
                 "normal_about_default": ("fraction",), "seed": ()}


class Draw(Section):
    """One drawn parameter of the file: its distribution, that distribution's numbers and their source."""

    distribution: Literal["uniform", "normal", "uniform_about_default", "normal_about_default", "seed"]
    source: str = Field(min_length=1, description="where the spread comes from")
    low: float | None = None
    high: float | None = None
    mean: float | None = None
    std: float | None = None
    fraction: float | None = None

    @model_validator(mode="after")
    def _its_numbers(self) -> Draw:
        keys = DISTRIBUTIONS[self.distribution]
        given = [k for k in ("low", "high", "mean", "std", "fraction") if getattr(self, k) is not None]
        if sorted(given) != sorted(keys):
            raise relation(next(iter(set(given) ^ set(keys))),
                           f"{self.distribution} expects the numbers {', '.join(keys) or '(none)'}, got "
                           f"{', '.join(given) or 'none'}")
        if (self.std or 0) < 0 or (self.fraction or 0) < 0:
            raise relation("std" if self.std is not None else "fraction", "expected >= 0")
        if self.low is not None and self.high is not None and not self.low <= self.high:
            raise relation("high", f"expected >= low ({self.low:g})")
        return self


class UncertaintyFile(Section):
    """`robots/<robot>/uncertainty.yaml`: the values every draw sets and the distribution of each drawn one."""

    source: str = Field(min_length=1, description="where the uncertainty comes from")
    set: dict[str, ParamValue] = Field(default_factory=dict, description="values every draw uses")
    draw: dict[str, Draw] = Field(description="parameter -> its distribution")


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
    data = validate(load_yaml(path, StudyError), UncertaintyFile, path, StudyError)
    drawn = [Uncertain(str(name), entry["distribution"], tuple(float(entry[k]) for k in DISTRIBUTIONS[
        entry["distribution"]]), entry["source"]) for name, entry in data["draw"].items()]
    return Uncertainty(path, data["source"], data["set"], tuple(drawn))
