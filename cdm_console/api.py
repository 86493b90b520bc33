"""The public interface for plug-ins: everything a third-party controller or robot kit may import.

Import only from here (`from cdm_console.api import ...`); every other module is private and may
change between releases without notice. Conventions throughout: SI units inside the code (rad,
rad/s, N, N·m, m, kg, s); a `Param` declares the unit its values are given and shown in and
converts with `ParamSet.si(name)`. 3D positions are in the world frame of the robot's URDF root,
z up, in metres; the console looks along +y at the x-z plane, so planar robots move in x-z.

A controller for the LIMS elbow (`cdm_console.controllers` entry point, a `ControllerPlugin` with
robot 'lims_elbow') is built as `factory(knowledge: ElbowKnowledge, params: ParamSet, dt: float)`
and implements `LimsController`: `configure()` re-reads `params` after a live change, `reset()`
starts its states at t = 0, and `step(measurement, reference, tau_m)` runs once per joint-loop tick
(dt = 1 ms) and returns a `ControlOutput` whose `DriveCommand` the motor drive executes: the cable
loop (`MotorSetpoint`) is the same for every controller, so torque reaches the joint only through
the cables. Angles: θ is the joint angle (rad; θ > 0 lowers the forearm), q the motor angle at the
drum (rad, zeroed by homing at θ = 0); `tau_m` (N·m) is the joint-torque bound of the run. The
controller sees only `Measurement` (encoders) and `ElbowKnowledge` (nominal model), never the plant.

A robot kit (`cdm_console.kits` entry point) implements `RobotKit` plus `urdf_path` (its URDF,
drawn by the console) and builds `Simulation`s: `snapshot()` returns a `Snapshot` (joint angles
by URDF joint name, `CableView`s, named scalar signals) and `plot_specs()` the `PlotSpec`s of the
live plots; `ParamChanges` gives a kit the same live-change behaviour as the shipped robots.
`load_yaml` reads a robot file (a one-line `RobotFileError` naming the file otherwise); `get_kit`,
`robot_names` and `check_plugins` look robots up as the console does (for a plug-in's tests).
"""

from __future__ import annotations

from cdm_console.control.lims.base import ControlOutput, LimsController
from cdm_console.control.lims.cable_loop import CABLE_LOOP_PARAMS, KBAR_PARAM, MotorSetpoint
from cdm_console.control.lims.knowledge import ElbowKnowledge, Kinematics, Measurement
from cdm_console.control.lims.proposed import saturate
from cdm_console.control.trajectories import Reference
from cdm_console.model.lims.drive import DriveCommand
from cdm_console.model.robot_file import RobotFileError, load_yaml
from cdm_console.params import Param, ParamError, ParamSet
from cdm_console.plugins import ControllerPlugin
from cdm_console.registry import RobotKit, check_plugins, get_kit, robot_names
from cdm_console.sim.param_changes import ParamChanges
from cdm_console.sim.recorder import Recorder
from cdm_console.sim.simulation import (
    CableView,
    GaugeView,
    Health,
    ObstacleView,
    PathView,
    PlotSpec,
    Simulation,
    Snapshot,
)

__all__ = [
    "CABLE_LOOP_PARAMS",
    "KBAR_PARAM",
    "CableView",
    "ControlOutput",
    "ControllerPlugin",
    "DriveCommand",
    "ElbowKnowledge",
    "GaugeView",
    "Health",
    "Kinematics",
    "LimsController",
    "Measurement",
    "MotorSetpoint",
    "ObstacleView",
    "Param",
    "ParamChanges",
    "ParamError",
    "ParamSet",
    "PathView",
    "PlotSpec",
    "Recorder",
    "Reference",
    "RobotFileError",
    "RobotKit",
    "Simulation",
    "Snapshot",
    "check_plugins",
    "get_kit",
    "load_yaml",
    "robot_names",
    "saturate",
]
