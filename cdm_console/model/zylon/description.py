"""What the Zylon arm IS, read from `robots/zylon_6dof/robot.yaml` and converted to SI.

Each number in the file is ``{value, unit, source}`` (lists for per-module values); a missing
field, an unknown unit or a non-physical value is refused with a message naming the field.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from cdm_console.resources import ROBOTS_DIR

#: Folder of this robot's files.
ROBOT_DIR = ROBOTS_DIR / "zylon_6dof"

#: Units the file may use, with their factor to SI.
_UNITS: dict[str, float] = {
    "kg": 1.0,
    "mm": 1e-3,
    "m": 1.0,
    "rad": 1.0,
    "m/s²": 1.0,
    "N": 1.0,
    "N·s": 1.0,
    "s": 1.0,
    "m/(s·rad)": 1.0,
    "m/rad": 1.0,
    "-": 1.0,
    "bit": 1.0,
}


class DescriptionError(ValueError):
    """robot.yaml was refused; the message names the field and what was expected."""


@dataclass(frozen=True)
class CableParams:
    """Four-element (Burgers) model of one cable, per unit strain (Table 1, Fig. 1)."""

    k1_n: float
    """Series spring k_1 (N per unit strain)."""
    c2_ns: float
    """Series damper c_2 (N·s per unit strain rate)."""
    k3_n: float
    """Retarded-elasticity spring k_3 (N)."""
    c3_ns: float
    """Retarded-elasticity damper c_3 (N·s)."""

    @property
    def d1(self) -> float:
        """d_1 = (c_2 + c_3)/(c_2 c_3), 1/(N·s) (Section 2.3.1)."""
        return (self.c2_ns + self.c3_ns) / (self.c2_ns * self.c3_ns)

    @property
    def d2(self) -> float:
        """d_2 = 1/c_3, 1/(N·s) (Section 2.3.1)."""
        return 1.0 / self.c3_ns

    def as_array(self) -> np.ndarray:
        """(k1, c2, k3, c3) as an array, for draws and comparisons."""
        return np.array([self.k1_n, self.c2_ns, self.k3_n, self.c3_ns])


@dataclass(frozen=True)
class ArmGeometry:
    """The six modules (Table 2), base to tip, in SI."""

    mass_kg: np.ndarray
    com_m: np.ndarray
    """CoM distance from the module's joint axis along its link."""
    link_length_m: np.ndarray
    pulley_radius_m: np.ndarray
    cable_length_m: np.ndarray
    inertia_yy_kgm2: np.ndarray
    """Inertia about the CoM, about the joint-axis direction (assumption, see robot.yaml)."""
    joint_limit_rad: float
    gravity_m_s2: float

    @property
    def n(self) -> int:
        """Number of joints."""
        return len(self.mass_kg)


@dataclass(frozen=True)
class ZylonDescription:
    """Everything robot.yaml says: arm, nominal cable and its uncertainty, controller and experiment defaults."""

    arm: ArmGeometry
    cable: CableParams
    cable_uncertainty: CableParams
    """Half-widths of Table 1's uncertainty on each cable parameter."""
    pretension_n: float
    joint_encoder_bits: int
    """Resolution of the joint encoders of the sampled sensor model (assumption, see robot.yaml)."""
    tension_resolution_n: float
    """Resolution of the cable-tension reading the strains are measured from (assumption)."""
    kp3_default: np.ndarray
    kp4_default: np.ndarray
    hold_s: float
    step_interval_s: float
    last_interval_s: float
    steps: int
    step_amplitude_rad: float


def _quantity(section: dict[str, Any], key: str, where: str, *, size: int | None = None) -> Any:
    """One ``{value, unit, source}`` entry in SI: a float, or an array of `size` floats."""
    field = f"{where}.{key}"
    entry = section.get(key)
    if not isinstance(entry, dict) or "value" not in entry or "unit" not in entry or "source" not in entry:
        raise DescriptionError(f"{field}: expected {{value, unit, source}}, got {entry!r}")
    unit = entry["unit"]
    if unit not in _UNITS:
        raise DescriptionError(f"{field}.unit: unknown unit {unit!r}; known: {', '.join(_UNITS)}")
    value = entry["value"]
    if size is None:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise DescriptionError(f"{field}.value: expected a number, got {value!r}")
        return float(value) * _UNITS[unit]
    array = np.asarray(value, dtype=float)
    if array.shape != (size,) or not np.all(np.isfinite(array)):
        raise DescriptionError(f"{field}.value: expected {size} finite numbers, got {value!r}")
    return array * _UNITS[unit]


def _positive(value: Any, field: str) -> Any:
    if not np.all(np.asarray(value) > 0):
        raise DescriptionError(f"{field}: must be > 0 (non-physical), got {value!r}")
    return value


def _cable(section: dict[str, Any], *, uncertainty: bool) -> CableParams:
    values = []
    for key in ("k1", "c2", "k3", "c3"):
        entry = section.get(key)
        scale = _quantity(section, key, "cable")
        if uncertainty:
            if not isinstance(entry.get("uncertainty"), (int, float)):
                raise DescriptionError(f"cable.{key}.uncertainty: expected a number (Table 1)")
            scale = float(entry["uncertainty"]) * _UNITS[entry["unit"]]
        values.append(_positive(scale, f"cable.{key}"))
    return CableParams(*values)


def load_description(path: Path | None = None) -> ZylonDescription:
    """Parse and validate robot.yaml (default: the shipped one)."""
    path = path or ROBOT_DIR / "robot.yaml"
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    arm, cable, ctrl, exp, sensors = (data.get(k) or {} for k in ("arm", "cable", "controller", "experiment",
                                                                   "sensors"))
    n = len((arm.get("module_mass") or {}).get("value") or [])
    if n < 1:
        raise DescriptionError("arm.module_mass.value: expected one mass per module")
    per_module = {
        key: _positive(_quantity(arm, key, "arm", size=n), f"arm.{key}")
        for key in ("module_mass", "module_com", "link_length", "pulley_radius", "cable_length")
    }
    inertia_model = (arm.get("inertia_model") or {}).get("value")
    if inertia_model != "solid_cylinder":
        raise DescriptionError(f"arm.inertia_model.value: expected 'solid_cylinder', got {inertia_model!r}")
    mass, radius, length = per_module["module_mass"], per_module["pulley_radius"], per_module["link_length"]
    geometry = ArmGeometry(
        mass_kg=mass,
        com_m=per_module["module_com"],
        link_length_m=length,
        pulley_radius_m=radius,
        cable_length_m=per_module["cable_length"],
        inertia_yy_kgm2=mass * (3.0 * radius**2 + length**2) / 12.0,
        joint_limit_rad=_positive(_quantity(arm, "joint_limit", "arm"), "arm.joint_limit"),
        gravity_m_s2=_positive(_quantity(arm, "gravity", "arm"), "arm.gravity"),
    )
    return ZylonDescription(
        arm=geometry,
        cable=_cable(cable, uncertainty=False),
        cable_uncertainty=_cable(cable, uncertainty=True),
        pretension_n=_positive(_quantity(cable, "pretension", "cable"), "cable.pretension"),
        joint_encoder_bits=int(_positive(_quantity(sensors, "joint_encoder_bits", "sensors"),
                                         "sensors.joint_encoder_bits")),
        tension_resolution_n=_positive(_quantity(sensors, "tension_resolution", "sensors"),
                                       "sensors.tension_resolution"),
        kp3_default=_positive(_quantity(ctrl, "kp3", "controller", size=n), "controller.kp3"),
        kp4_default=_positive(_quantity(ctrl, "kp4", "controller", size=n), "controller.kp4"),
        hold_s=_positive(_quantity(exp, "hold", "experiment"), "experiment.hold"),
        step_interval_s=_positive(_quantity(exp, "step_interval", "experiment"), "experiment.step_interval"),
        last_interval_s=_positive(_quantity(exp, "last_interval", "experiment"), "experiment.last_interval"),
        steps=int(_positive(_quantity(exp, "steps", "experiment"), "experiment.steps")),
        step_amplitude_rad=_positive(_quantity(exp, "step_amplitude", "experiment"), "experiment.step_amplitude"),
    )
