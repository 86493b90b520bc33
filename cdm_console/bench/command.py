"""`cdm-console bench`: how fast each robot runs, beside a yardstick, on this machine under its load.

Prints the machine and its load, whether the numba caches were cold, each experiment's loop
(real-time factor by wall and by CPU time), the LIMS Exp 1 loop beside the independent reference
of `bench.reference`, and whole processes (start-up, `run --json`, the reference) with their
wall time and peak memory, each the median of `PROCESS_SAMPLES` processes (a shared machine's speed
moves between two of them). CPU times are shown because a shared machine inflates wall times.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import time
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from cdm_console import jit
from cdm_console.registry import get_kit, robot_names
from cdm_console.sim.numba_cache import compiled_in_this_process
from cdm_console.sim.runner import first_ticks, run_to_end


def _machine() -> str:
    load = ", ".join(f"{v:.2f}" for v in os.getloadavg())
    return f"{platform.machine()} {os.cpu_count()} CPUs, Python {platform.python_version()}, load average {load}"


def stale_bytecode(sources: Iterable[Path]) -> list[Path]:
    """The sources with no up-to-date .pyc: each process that imports one compiles it from source."""
    stale = []
    for source in sources:
        cached = Path(importlib.util.cache_from_source(str(source)))
        if not cached.is_file() or cached.stat().st_mtime < source.stat().st_mtime:
            stale.append(source)
    return stale


def _bytecode() -> str:
    """Whether the package's loaded modules have cached bytecode (PYTHONDONTWRITEBYTECODE with an editable
    checkout leaves none, and every process then compiles ~70 modules: ~0.1 s of a LIMS run)."""
    loaded = [Path(m.__file__) for name, m in list(sys.modules.items())  # Python sources (not the compiled kernels)
              if name.split(".")[0] == "cdm_console" and str(getattr(m, "__file__", None)).endswith(".py")]
    stale = stale_bytecode(loaded)
    if not stale:
        return f"bytecode: cached for all {len(loaded)} loaded package modules"
    folder = Path(__file__).resolve().parents[1]
    return (f"bytecode: NOT cached for {len(stale)} of {len(loaded)} loaded package modules (every process compiles "
            f"them from source; `python -m compileall -q {folder}` once, with PYTHONDONTWRITEBYTECODE unset)")


#: Run a module as __main__ and report the process's own peak memory (VmHWM: reset at exec, unlike
#: getrusage's maxrss, which keeps the forking parent's) on stderr at exit, and for `run` the time from
#: the process's start (/proc, 10 ms ticks) to its first line of work (entering `run_to_end`).
_MEASURED = ("import atexit, os, runpy, sys\n"
             "def since_start():\n"
             "    start = int(open('/proc/self/stat').read().rsplit(')', 1)[1].split()[19])\n"
             "    return float(open('/proc/uptime').read().split()[0]) - start / os.sysconf('SC_CLK_TCK')\n"
             "if sys.argv[2:3] == ['run']:\n"
             "    import cdm_console.sim.runner as runner\n"
             "    whole = runner.run_to_end\n"
             "    def timed(*args, **kwargs):\n"
             "        sys.stderr.write(f'FIRST_WORK_S {since_start():.3f}\\n')\n"
             "        return whole(*args, **kwargs)\n"
             "    runner.run_to_end = timed\n"
             "def report():\n"
             "    peak = [line for line in open('/proc/self/status') if line.startswith('VmHWM')]\n"
             "    sys.stderr.write('PEAK_RSS_KB ' + (peak[0].split()[1] if peak else 'nan') + '\\n')\n"
             "atexit.register(report)\n"
             "sys.argv = sys.argv[1:]\n"
             "runpy.run_module(sys.argv[0], run_name='__main__', alter_sys=True)\n")


#: Processes run per whole-process figure; the table gives their median (and the range of first work).
PROCESS_SAMPLES = 3


def _process(module: str, *argv: str) -> dict[str, Any]:
    """`_one_process` `PROCESS_SAMPLES` times: the median wall, CPU and first work, the largest peak memory, the
    first work's range, and the last exit code and output that is not 0 (else the last)."""
    samples = [_one_process(module, *argv) for _ in range(PROCESS_SAMPLES)]
    failed = [sample for sample in samples if sample["rc"] != 0]
    first_work = [sample["first_work_s"] for sample in samples]
    medians = {key: statistics.median(sample[key] for sample in samples) for key in ("wall_s", "cpu_s", "first_work_s")}
    return {**(failed or samples)[-1], **medians, "rss_mb": max(sample["rss_mb"] for sample in samples),
            "first_work_range_s": (min(first_work), max(first_work))}


def _one_process(module: str, *argv: str) -> dict[str, Any]:
    """Run `python -m module argv...` to its end: wall time, CPU time and peak resident memory (MB)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    child = subprocess.run([sys.executable, "-c", _MEASURED, module, *argv], capture_output=True, text=True,
                           check=False)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    peak = [line.split()[1] for line in child.stderr.splitlines() if line.startswith("PEAK_RSS_KB")]
    first = [line.split()[1] for line in child.stderr.splitlines() if line.startswith("FIRST_WORK_S")]
    return {"wall_s": wall, "rss_mb": float(peak[0]) / 1024.0 if peak else float("nan"), "rc": child.returncode,
            "stdout": child.stdout, "first_work_s": float(first[0]) if first else float("nan"),
            "cpu_s": after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime}


def _warm_up(robot: str) -> str:
    """Build and step each robot once before timing, and say whether that compiled (a cold numba cache)."""
    kit = get_kit(robot)
    start = time.perf_counter()
    first_ticks(kit.build(kit.default_experiment, kit.default_controller))
    spent = time.perf_counter() - start
    compiled = len(compiled_in_this_process())
    state = f"cold: {compiled} kernels compiled so far in this process" if compiled else "warm"
    return f"{robot}: first build and tick {spent:.2f} s (numba cache {state})"


def _kernels() -> str:
    """Which kernels this process (and so each whole process below) runs: compiled ahead of time, or the JIT's."""
    if jit.compiled_module() is not None:
        return f"kernels: compiled ahead of time ({jit.AOT_MODULE}, built from these kernel sources); no numba in a run"
    if jit.switched_to_jit():
        return "kernels: numba's JIT (switched from the compiled ones: a kernel was called with undeclared types)"
    return f"kernels: numba's JIT ({jit.kernel_note() or jit.KERNELS_ENV + '=jit'})"


def _time_run(kit: Any, experiment: str, controller: str) -> tuple[float, float, float]:
    """(sim seconds, loop wall, loop CPU) of one run to its end."""
    sim = kit.build(experiment, controller)
    cpu = time.process_time()
    wall = run_to_end(sim)
    return sim.t, wall, time.process_time() - cpu


def cmd_bench(args: argparse.Namespace) -> int:
    """Time every experiment of every (chosen) robot, the LIMS yardstick and whole processes."""
    robots = args.robot or robot_names()
    print(f"machine: {_machine()}")
    for robot in robots:
        print(_warm_up(robot))
    print(_kernels())
    print(_bytecode())
    print(f"\n{'robot':12s} {'experiment':14s} {'controller':12s} {'sim s':>7s} {'wall s':>8s} {'x RT':>8s} "
          f"{'CPU s':>7s} {'x RT CPU':>9s}")
    exp1_loop: tuple[float, float, float] | None = None
    loops: dict[str, float] = {}
    for robot in robots:
        kit = get_kit(robot)
        controllers = kit.controllers if args.all_controllers else (kit.default_controller,)
        for experiment in kit.experiments:
            for controller in controllers:
                sim_s, wall, cpu = _time_run(kit, experiment, controller)
                if (robot, experiment, controller) == ("lims_elbow", "exp1", "proposed"):
                    exp1_loop = (sim_s, wall, cpu)
                if (experiment, controller) == (kit.default_experiment, kit.default_controller):
                    loops[robot] = sim_s / max(cpu, 1e-9)
                print(f"{robot:12s} {experiment:14s} {controller:12s} {sim_s:7.1f} {wall:8.3f} "
                      f"{sim_s / max(wall, 1e-9):8.1f} {cpu:7.3f} {sim_s / max(cpu, 1e-9):9.1f}", flush=True)
    if args.loops_only:
        return 0
    reference = None
    if exp1_loop is not None:
        reference = _process("cdm_console.bench.reference")
        figures = json.loads(reference["stdout"])
        sim_s, wall, cpu = exp1_loop
        ref_sim = figures["sim_s"]
        print(f"\nLIMS Exp 1 loop (proposed, 0 kg): {sim_s / wall:.1f}x real time by wall, {sim_s / cpu:.1f}x by CPU; "
              f"the independent numpy reference (bench/reference.py) {ref_sim / figures['loop_s']:.1f}x by wall, "
              f"{ref_sim / figures['loop_cpu_s']:.1f}x by CPU; the loop is {figures['loop_s'] / wall:.1f}x faster by "
              f"wall, {figures['loop_cpu_s'] / cpu:.1f}x by CPU time (reference MAE {figures['mae_deg']:.6f} deg)")
        print(f"  reference whole process (median of {PROCESS_SAMPLES}): {reference['wall_s']:.2f} s wall, "
              f"{reference['cpu_s']:.2f} s CPU, "
              f"peak RSS {reference['rss_mb']:.0f} MB")
    print(f"\nwhole processes, the median of {PROCESS_SAMPLES} each (first work: median, and its range):")
    print(f"{'whole process':44s} {'wall s':>8s} {'CPU s':>7s} {'peak RSS MB':>12s} {'first work s':>13s}")
    commands = [("cdm-console --help", ["--help"])]
    commands += [(f"cdm-console run --robot {robot} --json", ["run", "--robot", robot, "--json"]) for robot in robots]
    processes = {}
    for label, argv in commands:
        processes[argv[-2] if argv[0] == "run" else "help"] = result = _process("cdm_console.cli", *argv)
        failed = "" if result["rc"] == 0 else f"  (exit code {result['rc']})"
        low, high = result["first_work_range_s"]
        first = "" if argv[0] != "run" else f" {result['first_work_s']:13.2f} ({low:.2f}-{high:.2f})"
        print(f"{label:44s} {result['wall_s']:8.2f} {result['cpu_s']:7.2f} {result['rss_mb']:12.0f}{first}{failed}",
              flush=True)
    print("\nissue targets (loops by CPU time; whole processes by wall time, which a loaded machine inflates):")
    for line in target_lines(loops, exp1_loop, reference, processes):
        print(f"  {line}")
    print(f"\nload average after: {', '.join(f'{v:.2f}' for v in os.getloadavg())}")
    return 0


def target_lines(loops: dict[str, float], exp1_loop: tuple[float, float, float] | None,
                 reference: dict[str, Any] | None, processes: dict[str, dict[str, Any]]) -> list[str]:
    """One line per speed target that this bench measured: the figure, the target and met / NOT met."""
    checks: list[tuple[str, float, str, float]] = []  # (what, value, comparison, target)
    for robot, target in (("lims_elbow", 150.0), ("cdsm_3dof", 40.0)):
        if robot in loops:
            checks.append((f"{robot} default run loop, x real time", loops[robot], ">=", target))
    if exp1_loop is not None and reference is not None:
        ref = json.loads(reference["stdout"])
        checks.append(("LIMS Exp 1 loop / reference loop (CPU)", ref["loop_cpu_s"] / exp1_loop[2], ">=", 6.0))
        if "lims_elbow" in processes:
            checks.append(("LIMS Exp 1 process wall / reference process wall",
                           processes["lims_elbow"]["wall_s"] / reference["wall_s"], "<=", 1.0))
    limits = {"help": ("cdm-console --help wall, s", 0.3), "lims_elbow": ("LIMS Exp 1 process wall, s", 0.5),
              "zylon_6dof": ("Zylon 450 s process wall, s", 4.0)}
    for key, (what, target) in limits.items():
        if key in processes:
            checks.append((what, processes[key]["wall_s"], "<=", target))
            checks.append((what.replace("wall", "CPU") + " (idle-machine wall >= this)", processes[key]["cpu_s"], "<=",
                           target))
    for key, result in processes.items():
        if key != "help":
            checks.append((f"{key} run --json to its first work (wall), s", result["first_work_s"], "<=", 0.3))
    for key, result in processes.items():
        if key != "help":
            checks.append((f"{key} process peak RSS, MB", result["rss_mb"], "<=", 160.0))
    lines = []
    for what, value, comparison, target in checks:
        met = value >= target if comparison == ">=" else value <= target
        lines.append(f"{what:52s} {value:8.2f} {comparison} {target:g}: {'met' if met else 'NOT met'}")
    return lines
