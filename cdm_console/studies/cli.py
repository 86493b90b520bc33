"""`cdm-console study ...`: declare and run grids, Monte-Carlo draws and tuning; list, show, export, remove, report.

Every refusal (unknown parameter, empty range, budget of 0, unreachable scheduler, bad name) is one
line on stderr with exit code 2, before anything is written. Ctrl-C keeps the finished rows (exit 130).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from cdm_console.params import parse_assignments
from cdm_console.registry import robot_choices
from cdm_console.studies import studies_root

if TYPE_CHECKING:  # the spec and store need numpy, pydantic and PyYAML: loaded by the handlers, not by --help
    from cdm_console.studies.spec import StudySpec


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add `study` and its commands to the `cdm-console` argument parser."""
    parser = subparsers.add_parser("study", help="grids, Monte-Carlo draws and gain tuning on a Dask cluster",
                                   description=f"Studies live in {studies_root()}.")
    commands = parser.add_subparsers(dest="study_command", required=True, metavar="COMMAND")
    grid = commands.add_parser("grid", help="run every combination of 1-3 parameters' values")
    grid.add_argument("--vary", action="append", default=[], metavar="NAME=START:STOP:COUNT",
                      help="axis: START:STOP:COUNT, log:START:STOP:COUNT or V1,V2,... (repeat for 2-3 axes)")
    mc = commands.add_parser("mc", help="Monte-Carlo draws over the robot's declared uncertainty")
    mc.add_argument("--draws", type=int, required=True)
    tune = commands.add_parser("tune", help="minimise --objective over --gain ranges within --budget runs")
    tune.add_argument("--gain", action="append", default=[], metavar="NAME=LOW:HIGH")
    tune.add_argument("--budget", type=int, required=True, help="number of runs")
    tune.add_argument("--batch", type=int, default=8, help="runs asked of the optimiser at a time (default 8)")
    from_file = commands.add_parser("run", help="run (or resume) the study a YAML file declares")
    from_file.add_argument("file", type=Path)
    resume = commands.add_parser("resume", help="run the missing rows of a stored study")
    resume.add_argument("name")
    for sub in (grid, mc, tune):
        _add_base_args(sub)
        sub.set_defaults(func=cmd_new)
    for sub in (grid, mc, tune, from_file, resume):
        sub.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask scheduler (default: a LocalCluster)")
        sub.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
        sub.add_argument("--quiet", action="store_true", help="no progress bar")
    from_file.set_defaults(func=cmd_file)
    resume.set_defaults(func=cmd_resume)
    commands.add_parser("list", help="every stored study").set_defaults(func=cmd_list)
    show = commands.add_parser("show", help="a study's spec and summary")
    show.add_argument("name")
    show.set_defaults(func=cmd_show)
    export = commands.add_parser("export", help="write a study's rows as CSV or Parquet")
    export.add_argument("name")
    export.add_argument("--format", choices=("csv", "parquet"), default="csv")
    export.add_argument("--out", type=Path, required=True)
    export.set_defaults(func=cmd_export)
    rm = commands.add_parser("rm", help="delete a stored study")
    rm.add_argument("name")
    rm.set_defaults(func=cmd_rm)
    report = commands.add_parser("report", help="an HTML report with the study's plots")
    report.add_argument("name")
    report.add_argument("--out", type=Path, help="HTML file (default: the study folder's report.html)")
    report.set_defaults(func=cmd_report)
    plot = commands.add_parser("plot", help="a study's main figure as PNG; Monte-Carlo studies' --metric overlaid")
    plot.add_argument("names", nargs="+", metavar="NAME")
    plot.add_argument("--out", type=Path, required=True, help="PNG file")
    plot.add_argument("--metric", action="append", default=[], help="Monte-Carlo: metric(s) to draw (repeatable)")
    plot.set_defaults(func=cmd_plot)


def _add_base_args(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--name", required=True)
    parser.add_argument("--robot", default="lims_elbow", choices=robot_choices())
    parser.add_argument("--experiment")
    parser.add_argument("--controller")
    parser.add_argument("--calibration", default="none")
    parser.add_argument("--set", dest="assignments", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--constraint", action="append", default=[], metavar="'METRIC OP NUMBER'")
    parser.add_argument("--objective", default="", metavar="METRIC", help="metric to minimise or rank by")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--save-sessions", action="store_true",
                        help="also record every run's session (in the study folder's sessions/)")


def spec_from_args(args: argparse.Namespace) -> StudySpec:
    """The spec the `grid`, `mc` or `tune` flags declare."""
    from cdm_console.studies.spec import Axis, StudySpec, Tuning, parse_axis, parse_gain, spec_from_dict

    data: dict[str, Any] = {"name": args.name, "kind": args.study_command, "robot": args.robot,
                            "experiment": args.experiment, "controller": args.controller,
                            "calibration": args.calibration, "base": parse_assignments(args.assignments),
                            "seed": args.seed, "constraints": args.constraint, "objective": args.objective,
                            "sessions": args.save_sessions}
    if args.study_command == "mc":
        data["draws"] = args.draws
    spec = spec_from_dict(data, "command line")
    if args.study_command == "grid":
        spec = StudySpec(**{**spec.__dict__, "axes": tuple(Axis(n, tuple(v)) for n, v in map(parse_axis, args.vary))})
    if args.study_command == "tune":
        gains = dict(map(parse_gain, args.gain))
        spec = StudySpec(**{**spec.__dict__, "tuning": Tuning(gains, args.budget, args.batch)})
    return spec


def cmd_new(args: argparse.Namespace) -> int:
    """Declare a study from flags and run it."""
    from cdm_console.studies.spec import validated

    return _run(validated(spec_from_args(args)), args)


def cmd_file(args: argparse.Namespace) -> int:
    """Run the study a YAML file declares."""
    from cdm_console.model.robot_file import load_yaml
    from cdm_console.studies.spec import StudyError, spec_from_dict, validated

    data = load_yaml(args.file, StudyError)  # the robot-file rules: YAML 1.2 numbers, duplicate keys refused
    return _run(validated(spec_from_dict(data, str(args.file))), args)


def cmd_resume(args: argparse.Namespace) -> int:
    """Run the missing rows of a stored study."""
    from cdm_console.studies import store
    from cdm_console.studies.spec import validated

    return _run(validated(store.load_spec(args.name)), args)


def _run(spec: StudySpec, args: argparse.Namespace) -> int:
    from cdm_console.studies import store
    from cdm_console.studies.cluster import dask_client
    from cdm_console.studies.engine import StudyInterrupted, prepare, run_study
    from cdm_console.studies.progress import ProgressBar
    from cdm_console.studies.spec import StudyError
    from cdm_console.studies.summary import summarise

    if args.workers is not None and args.workers < 1:
        raise StudyError(f"--workers: expected at least 1, got {args.workers}")
    prepare(spec)  # refuse a different stored spec before starting a cluster
    bar = ProgressBar(quiet=args.quiet)
    try:
        with dask_client(args.scheduler, args.workers, warm=spec, fork=True) as client:
            rows = run_study(spec, client, on_row=bar.update)
    except (StudyInterrupted, KeyboardInterrupt):  # KeyboardInterrupt: while the cluster starts or closes
        bar.close()
        if not (store.study_dir(spec.name) / store.SPEC_FILE).is_file():
            print("cdm-console: interrupted before the study started; nothing was written", file=sys.stderr)
            return 130
        kept = len(store.load_rows(spec.name))
        print(f"cdm-console: interrupted: {kept} rows kept in {store.study_dir(spec.name)}; "
              f"`cdm-console study resume {spec.name}` runs the rest", file=sys.stderr)
        return 130
    bar.close()
    print("\n".join(summarise(spec, rows).lines(spec)))
    print(f"  rows: {store.study_dir(spec.name) / store.ROWS_FILE}")
    return 0


def cmd_list(args: argparse.Namespace) -> int:
    """One line per stored study."""
    from cdm_console.studies import store

    for name in store.study_names():
        spec = store.load_spec(name)
        rows = store.load_rows(name)
        print(f"{name:24s} {spec.kind:5s} {spec.robot:12s} {spec.experiment:13s} {spec.controller:11s} "
              f"{len(rows)} rows")
    return 0


def cmd_show(args: argparse.Namespace) -> int:
    """The spec and the summary."""
    import yaml

    from cdm_console.studies import store
    from cdm_console.studies.summary import summarise

    spec = store.load_spec(args.name)
    print(yaml.safe_dump(spec.to_dict(), sort_keys=False).rstrip())
    print("\n".join(summarise(spec, store.load_rows(args.name)).lines(spec)))
    return 0


def cmd_export(args: argparse.Namespace) -> int:
    """Rows as CSV or Parquet."""
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    from cdm_console.studies import store
    from cdm_console.studies.spec import StudyError

    path = store.existing_study_dir(args.name) / store.ROWS_FILE
    if not path.is_file():
        raise StudyError(f"study {args.name!r} has no rows yet")
    table = pq.read_table(path)
    try:
        (pacsv.write_csv if args.format == "csv" else pq.write_table)(table, str(args.out))
    except OSError as exc:
        raise StudyError(f"--out {args.out}: cannot write ({exc.strerror or exc})") from None
    print(f"wrote {table.num_rows} rows to {args.out}")
    return 0


def cmd_rm(args: argparse.Namespace) -> int:
    """Delete a study."""
    from cdm_console.studies import store

    print(f"removed {store.remove_study(args.name)}")
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    """Write the HTML report."""
    from cdm_console.studies.report import write_report

    print(f"wrote {write_report(args.name, args.out)}")
    return 0


def cmd_plot(args: argparse.Namespace) -> int:
    """Write one PNG: a study's first report figure, or Monte-Carlo studies' histograms of --metric overlaid."""
    from cdm_console.studies import store
    from cdm_console.studies.plots import overlaid_histograms
    from cdm_console.studies.report import figures, paper_values
    from cdm_console.studies.spec import StudyError
    from cdm_console.studies.summary import summarise

    studies = [(store.load_spec(n), store.load_rows(n)) for n in args.names]
    if len(studies) == 1 and not args.metric:
        spec, rows = studies[0]
        fig = figures(spec, rows, summarise(spec, rows).objective)[0]
    else:
        if any(spec.kind != "mc" for spec, _ in studies) or not args.metric:
            raise StudyError("plot: --metric and several studies need Monte-Carlo studies (histograms of --metric)")
        fig = overlaid_histograms(studies, args.metric, [paper_values(spec) for spec, _ in studies])
    try:
        fig.savefig(args.out, dpi=100)
    except OSError as exc:
        raise StudyError(f"--out {args.out}: cannot write ({exc.strerror or exc})") from None
    print(f"wrote {args.out}")
    return 0
