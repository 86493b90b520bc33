"""The report's figures: heatmap (2-D grid), lines (1-D grid), histograms (Monte-Carlo), tuning history.

Each function returns a matplotlib Figure (no pyplot, so it is safe off the main thread). Proof vs
practice: on gain grids the region where each paper's sufficient condition holds is outlined over
the region where runs were stable and met their constraints (violating cells crossed, failed grey).
"""

from __future__ import annotations

import math
from typing import Any

import matplotlib
import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from cdm_console.studies.grid import GridView
from cdm_console.studies.spec import StudySpec
from cdm_console.studies.summary import acceptable
from cdm_console.studies.tune import objective_value

CONDITION_COLOURS = ("#ff7f0e", "#e377c2", "#17becf", "#ffffff")


def _label(value: Any) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def outline(region: np.ndarray) -> list[list[tuple[float, float]]]:
    """Edges between cells inside `region` (a [y, x] boolean grid) and cells outside it or the border."""
    segments = []
    ny, nx = region.shape
    for iy, ix in zip(*np.nonzero(region), strict=True):
        for dy, dx, edge in ((1, 0, ((-0.5, 0.5), (0.5, 0.5))), (-1, 0, ((-0.5, -0.5), (0.5, -0.5))),
                             (0, 1, ((0.5, -0.5), (0.5, 0.5))), (0, -1, ((-0.5, -0.5), (-0.5, 0.5)))):
            y, x = iy + dy, ix + dx
            if not (0 <= y < ny and 0 <= x < nx and region[y, x]):
                segments.append([(ix + edge[0][0], iy + edge[0][1]), (ix + edge[1][0], iy + edge[1][1])])
    return segments


def heatmap(view: GridView, objective: str, title: str) -> Figure:
    """2-D grid: objective per cell, constraint-violating cells crossed, failed cells grey, conditions outlined."""
    fig = Figure(figsize=(7.5, 5.5), layout="constrained")
    ax = fig.subplots()
    cmap = matplotlib.colormaps["viridis"].with_extremes(bad="#bbbbbb")
    image = ax.imshow(np.ma.masked_invalid(view.objective), origin="lower", aspect="auto", cmap=cmap)
    fig.colorbar(image, ax=ax, label=objective)
    ny, nx = view.objective.shape
    bad_y, bad_x = np.nonzero(~view.acceptable & (view.status != ""))
    crosses = ax.scatter(bad_x, bad_y, marker="x", s=90, c="#d62728", linewidths=2,
                         label="outside constraints or failed")
    handles = [Patch(facecolor="#bbbbbb", label="failed (no objective)")]
    for colour, (name, holds) in zip(CONDITION_COLOURS, view.conditions.items(), strict=False):
        ax.add_collection(LineCollection(outline(holds), colors=colour, linewidths=3))
        fill = "holds everywhere" if holds.all() else "holds nowhere" if not holds.any() else "holds inside the outline"
        handles.append(Patch(facecolor="none", edgecolor=colour, linewidth=2.5, label=f"paper's {name}: {fill}"))
    handles.append(crosses)
    ax.set_xticks(range(nx), [_label(v) for v in view.x_values], rotation=45)
    ax.set_yticks(range(ny), [_label(v) for v in view.y_values])
    ax.set_xlabel(view.x_name)
    ax.set_ylabel(view.y_name)
    ax.set_title(title)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(0, -0.18), ncol=2, fontsize=8, frameon=False)
    return fig


def lines(view: GridView, objective: str, title: str) -> Figure:
    """1-D grid: objective against the parameter, unacceptable points crossed, conditions shaded."""
    fig = Figure(figsize=(7.5, 4.5), layout="constrained")
    ax = fig.subplots()
    x = np.array(view.x_values, dtype=float)
    y = view.objective[0]
    ax.plot(x, y, "o-", color="#1f77b4", label=objective)
    bad = ~view.acceptable[0] & (view.status[0] != "")
    ax.plot(x[bad], np.where(np.isnan(y[bad]), np.nanmin(y) if np.isfinite(y).any() else 0, y[bad]), "x",
            color="#d62728", ms=10, mew=2, label="outside constraints or failed")
    for colour, (name, holds) in zip(CONDITION_COLOURS[1:], view.conditions.items(), strict=False):
        ax.fill_between(x, 0, 1, where=holds[0], transform=ax.get_xaxis_transform(), color=colour, alpha=0.12,
                        step="mid", label=f"paper's {name} holds")
    ax.set_xlabel(view.x_name)
    ax.set_ylabel(objective)
    ax.set_title(title)
    ax.legend(fontsize=8)
    return fig


def histograms(spec: StudySpec, rows: list[dict[str, Any]], metrics: list[str], nominal: dict[str, float],
               paper: dict[str, float]) -> Figure:
    """Monte-Carlo: one histogram per metric with the nominal run (and the paper's value) marked."""
    fig = Figure(figsize=(4.2 * len(metrics), 3.8), layout="constrained")
    axes = fig.subplots(1, len(metrics), squeeze=False)
    for ax, metric in zip(axes[0], metrics, strict=True):
        values = _finite(rows, metric)
        ax.hist(values, bins=min(20, max(5, len(values) // 3)), color="#1f77b4", alpha=0.8)
        if metric in nominal:
            ax.axvline(nominal[metric], color="#d62728", lw=2, label=f"nominal run {nominal[metric]:.3g}")
        if metric in paper:
            ax.axvline(paper[metric], color="black", ls="--", lw=2, label=f"paper {paper[metric]:.3g}")
        ax.set_xlabel(metric)
        ax.set_ylabel("draws")
        ax.legend(fontsize=8)
    fig.suptitle(f"{spec.name}: {sum(r['run'] > 0 for r in rows)} draws of {spec.robot} / {spec.experiment} / "
                 f"{spec.controller}")
    return fig


def _finite(rows: list[dict[str, Any]], metric: str) -> list[float]:
    """The metric of every finished Monte-Carlo draw (run 0, the nominal run, left out)."""
    key = f"metric.{metric}"
    return [float(r[key]) for r in rows if r["status"] == "ok" and r["run"] > 0 and isinstance(r.get(key), (int, float))
            and not isinstance(r[key], bool) and math.isfinite(r[key])]


def overlaid_histograms(studies: list[tuple[StudySpec, list[dict[str, Any]]]], metrics: list[str],
                        papers: list[dict[str, float]]) -> Figure:
    """Several Monte-Carlo studies (e.g. one per controller): each metric's draws overlaid, the nominal runs
    (dashed) and the paper's values (`papers[i]` for study i; dotted) marked."""
    fig = Figure(figsize=(5.0 * len(metrics), 3.8), layout="constrained")
    axes = fig.subplots(1, len(metrics), squeeze=False)
    for ax, metric in zip(axes[0], metrics, strict=True):
        everything = [v for _, rows in studies for v in _finite(rows, metric)]
        use_log = bool(everything) and min(everything) > 0 and max(everything) / min(everything) > 20
        edges = (np.geomspace(min(everything), max(everything), 30) if use_log
                 else np.linspace(min(everything, default=0), max(everything, default=1), 30))
        colours = ("#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd")
        for colour, (spec, rows), paper in zip(colours, studies, papers, strict=False):
            ax.hist(_finite(rows, metric), bins=edges, alpha=0.6, color=colour,
                    label=f"{spec.controller} ({spec.name})")
            nominal = next((r.get(f"metric.{metric}") for r in rows if r["run"] == 0 and r["status"] == "ok"), None)
            if isinstance(nominal, (int, float)):
                ax.axvline(nominal, color=colour, lw=2, ls="--")
            if metric in paper:
                ax.axvline(paper[metric], color=colour, lw=2, ls=":")
        if use_log:
            ax.set_xscale("log")
        ax.set_xlabel(f"{metric} (dashed: nominal run; dotted: paper)")
        ax.set_ylabel("draws")
        ax.legend(fontsize=8)
    spec = studies[0][0]
    fig.suptitle(f"{spec.robot} / {spec.experiment}: {sum(len(_finite(r, metrics[0])) for _, r in studies)} draws")
    return fig


def tuning_history(spec: StudySpec, rows: list[dict[str, Any]], reference: float | None) -> Figure:
    """Tuning: objective per run (infeasible crossed), the best feasible so far, the paper's gains' value."""
    fig = Figure(figsize=(7.5, 4.5), layout="constrained")
    ax = fig.subplots()
    runs = np.array([r["run"] for r in rows])
    values = np.array([objective_value(spec, r) for r in rows])
    feasible = np.array([acceptable(spec, r) for r in rows])
    ax.plot(runs[feasible], values[feasible], "o", color="#1f77b4", ms=4, label="within constraints")
    ax.plot(runs[~feasible], values[~feasible], "x", color="#d62728", ms=5, label="outside constraints")
    best = np.minimum.accumulate(np.where(feasible & np.isfinite(values), values, np.inf))
    ax.step(runs, np.where(np.isfinite(best), best, np.nan), where="post", color="black", label="best so far")
    if reference is not None and math.isfinite(reference):  # run 0 may have failed: then there is no line to draw
        ax.axhline(reference, color="#2ca02c", ls="--", label=f"paper's gains {reference:.4g}")
    if np.isfinite(best).any():
        i = int(np.argmin(best))
        ax.annotate(f"best {best[i]:.4g} (run {runs[i]})", (runs[i], best[i]), textcoords="offset points",
                    xytext=(10, 15), arrowprops={"arrowstyle": "->"})
    # log only over a range of positive objectives: one value (the first row) leaves no decade to span, and
    # matplotlib's log axis then collapses to zero height
    drawn = values[np.isfinite(values)]
    spans = drawn.size > 0 and drawn.min() > 0 and np.log10(drawn.max()) > np.log10(drawn.min())
    ax.set_yscale("log" if spans else "linear")
    ax.set_xlabel("run")
    ax.set_ylabel(spec.objective)
    ax.set_title(f"{spec.name}: tuning {', '.join(spec.tuning.gains)} ({len(rows)} of {spec.tuning.budget} runs)")
    ax.legend(fontsize=8)
    return fig
