"""What the Zylon arm IS, read from `robots/zylon_6dof/robot.yaml` and converted to SI.

Each number in the file is ``{value, unit, source}`` (lists for per-module values); its schema
(`model/zylon/schema.py`) refuses a missing field, an unknown unit or a non-physical value naming
the field.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cdm_console.model.robot_file import load_validated
from cdm_console.resources import ROBOTS_DIR

#: Folder of this robot's files.
ROBOT_DIR = ROBOTS_DIR / "zylon_6dof"

#: Longest random-step run: hold + steps and intervals (the recorder keeps one row per 10 ms tick).
MAX_RUN_S = 3600.0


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


def run_length_s(hold_s: float, step_interval_s: float, last_interval_s: float, steps: int) -> float:
    """Length of the random-step run: the hold, steps - 2 intervals, then the last two intervals."""
    return hold_s + (steps - 2) * step_interval_s + 2 * last_interval_s


def load_description(path: Path | None = None) -> ZylonDescription:
    """Parse and validate robot.yaml (default: the shipped one)."""
    path = path or ROBOT_DIR / "robot.yaml"
    data = load_validated(path, "cdm_console.model.zylon.schema:SCHEMA")
    arm, cable, ctrl, exp = data["arm"], data["cable"], data["controller"], data["experiment"]
    mass, radius, length = (np.array(arm[k]) for k in ("module_mass", "pulley_radius", "link_length"))
    geometry = ArmGeometry(
        mass_kg=mass,
        com_m=np.array(arm["module_com"]),
        link_length_m=length,
        pulley_radius_m=radius,
        cable_length_m=np.array(arm["cable_length"]),
        inertia_yy_kgm2=mass * (3.0 * radius**2 + length**2) / 12.0,
        joint_limit_rad=arm["joint_limit"],
        gravity_m_s2=arm["gravity"],
    )
    keys = ("k1", "c2", "k3", "c3")
    return ZylonDescription(
        arm=geometry,
        cable=CableParams(*(cable[k]["value"] for k in keys)),
        cable_uncertainty=CableParams(*(cable[k]["uncertainty"] for k in keys)),
        pretension_n=cable["pretension"],
        joint_encoder_bits=int(data["sensors"]["joint_encoder_bits"]),
        tension_resolution_n=data["sensors"]["tension_resolution"],
        kp3_default=np.array(ctrl["kp3"]),
        kp4_default=np.array(ctrl["kp4"]),
        hold_s=exp["hold"],
        step_interval_s=exp["step_interval"],
        last_interval_s=exp["last_interval"],
        steps=int(exp["steps"]),
        step_amplitude_rad=exp["step_amplitude"],
    )
