"""`--help` of every command imports only the argument tree: no numerics, robot-file or console library.

Structural, not timed: the heavy modules are what makes start-up slow, so their absence is checked.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

HEAVY = ("numpy", "pinocchio", "numba", "scipy", "pydantic", "yaml", "dask", "viser")

SCRIPT = textwrap.dedent("""
    import argparse, contextlib, io, json, sys
    from cdm_console.cli import build_parser, main

    def commands(parser, prefix):
        yield prefix
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                for name, sub in action.choices.items():
                    yield from commands(sub, [*prefix, name])

    heavy = {heavy!r}
    report = []
    for argv in commands(build_parser(), []):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            try:
                main([*argv, "--help"])
                code = None
            except SystemExit as exc:
                code = exc.code
        report.append({{"argv": argv, "code": code, "usage": out.getvalue().startswith("usage:"),
                        "heavy": [m for m in heavy if m in sys.modules]}})
    print(json.dumps(report))
""")


def test_every_help_imports_no_heavy_module() -> None:
    """`cdm-console [COMMAND ...] --help` for every command prints its usage with none of HEAVY loaded."""
    done = subprocess.run([sys.executable, "-c", SCRIPT.format(heavy=HEAVY)], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout.splitlines()[-1])
    assert len(report) > 10  # the top level, run, params, bench, serve and the plug-in commands' own commands
    for entry in report:
        assert entry["code"] == 0 and entry["usage"], entry
        assert entry["heavy"] == [], f"cdm-console {' '.join(entry['argv'])} --help imported {entry['heavy']}"
