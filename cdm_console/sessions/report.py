"""`sessions report`: an HTML page with the paper-style figures and the metrics of some sessions.

The page is `static/report/report.html` filled in with `string.Template`; the figures are PNG
files beside it (see `paper_plots`), so the folder can be zipped, mailed or served as it is.
"""

from __future__ import annotations

import datetime as dt
import html
from pathlib import Path
from string import Template
from typing import Any

from cdm_console import __version__
from cdm_console.resources import STATIC_DIR
from cdm_console.sessions.paper_plots import draw_paper_figures
from cdm_console.sessions.session import Session

TEMPLATE = STATIC_DIR / "report" / "report.html"


class _Html(str):
    """A table cell that is already HTML (not escaped again)."""


def _cell(value: Any) -> str:
    if isinstance(value, _Html):
        return str(value)
    if value is None:
        return "<td>—</td>"
    if isinstance(value, bool):
        return f"<td>{'yes' if value else 'no'}</td>"
    if isinstance(value, (int, float)):
        return f'<td class="num">{value:.6g}</td>'
    return f"<td>{html.escape(str(value))}</td>"


def _table(header: list[str], rows: list[list[Any]]) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(_cell(v) for v in row) + "</tr>" for row in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


_COMPLETE = _Html("<td>complete</td>")
_INCOMPLETE = _Html('<td class="incomplete">incomplete (the recorder did not close it)</td>')


def _sessions_table(sessions: list[Session]) -> str:
    rows = []
    for s in sessions:
        m = s.meta
        rows.append(
            [
                s.name,
                m.get("robot"),
                m.get("experiment"),
                m.get("controller"),
                m.get("calibration"),
                round(s.duration_s, 3),
                _COMPLETE if s.complete else _INCOMPLETE,
                m.get("created_utc"),
            ]
        )
    return _table(["session", "robot", "experiment", "controller", "calibration", "sim s", "status", "recorded"], rows)


def _metrics_table(sessions: list[Session]) -> str:
    metrics = [s.meta.get("metrics") or {} for s in sessions]
    names = list(dict.fromkeys(name for m in metrics for name in m))
    if not names:
        return "<p>No metrics: none of these sessions was closed by its recorder.</p>"
    return _table(["metric", *[s.name for s in sessions]], [[n, *[m.get(n) for m in metrics]] for n in names])


def _changes(sessions: list[Session]) -> str:
    rows = [[s.name, c["t"], c["name"], c["value"]] for s in sessions for c in s.param_changes]
    return _table(["session", "t (s)", "parameter", "new value"], rows) if rows else "<p>None.</p>"


def write_report(sessions: list[Session], out_dir: Path) -> Path:
    """Write `index.html` and its figures for `sessions` into `out_dir`; returns the page's path."""
    if not sessions:
        raise ValueError("a report needs at least one session")
    sessions = [s.require_rows("report") for s in sessions]
    out_dir.mkdir(parents=True, exist_ok=True)
    figures = []
    for fig in draw_paper_figures(sessions, out_dir):
        notes = "".join(f'<div class="missing">not drawn for {html.escape(m)}</div>' for m in fig.missing)
        figures.append(
            f'<figure><img src="{fig.path.name}" alt="{html.escape(fig.caption)}">'
            f"<figcaption>{html.escape(fig.caption)}</figcaption>{notes}</figure>"
        )
    page = Template(TEMPLATE.read_text(encoding="utf-8")).substitute(
        title=html.escape("Session report: " + ", ".join(s.name for s in sessions)),
        version=__version__,
        generated=dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        sessions_table=_sessions_table(sessions),
        metrics_table=_metrics_table(sessions),
        figures="\n".join(figures),
        changes=_changes(sessions),
    )
    index = out_dir / "index.html"
    index.write_text(page, encoding="utf-8")
    return index
