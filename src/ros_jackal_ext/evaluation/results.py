"""results.csv and results.md: one row per run, tables shaped like thesis Tables 4.2-4.8.

Rows are formatted strings (fixed decimals) so that a live run and the analysis of its bag write
byte-identical metric columns. ``return`` is empty for rows recomputed from bags (a bag holds no
rewards). SD is the sample standard deviation (ddof = 1), which reproduces Table 4.8's time,
distance and collision columns from Tables 4.6/4.7 (its metric SDs, 31.25 and 20.41, do not
follow from the tables' own rows: those give 31.43 and 31.66).
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ros_jackal_ext.atomic import atomic_write_text
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.metrics import RunMetrics
from ros_jackal_ext.evaluation.paths import TestPath
from ros_jackal_ext.evaluation.score import (
    BARN_CLIP_ICRA2022,
    BARN_CLIP_LATER,
    ScoreConfig,
    barn_metric,
    navigation_score,
    spl,
)
from ros_jackal_ext.evaluation.statistics import success_with_ci

__all__ = ["COLUMNS", "compare_markdown", "read_csv", "result_row", "results_markdown",
           "summary", "write_csv"]

COLUMNS = ("path", "run", "world", "time_s", "distance_m", "collisions", "reached", "score",
           "failure", "distance_penalty", "time_penalty", "collision_penalty",
           "optimal_distance_m", "success", "spl", "barn_metric_2x", "barn_metric_4x", "steps",
           "return")
Row = dict[str, str]


def result_row(path: TestPath, run: int, metrics: RunMetrics, config: ScoreConfig,
               episode_return: float | None) -> Row:
    """The CSV row of one run (thesis score, BARN metric at both clips, SPL)."""
    b = navigation_score(distance=metrics.distance, time_s=metrics.time_s,
                         collisions=metrics.collisions, optimal_distance=path.optimal_distance,
                         reached=metrics.reached, config=config)
    barn_ok = metrics.reached and metrics.collisions == 0  # BARN: any contact fails the run
    barn = [barn_metric(success=barn_ok, time_s=metrics.time_s,
                        optimal_distance=path.optimal_distance, lower_clip=clip)
            for clip in (BARN_CLIP_LATER, BARN_CLIP_ICRA2022)]
    return {
        "path": path.name, "run": str(run), "world": path.world,
        "time_s": f"{metrics.time_s:.3f}", "distance_m": f"{metrics.distance:.4f}",
        "collisions": str(metrics.collisions), "reached": _yes(metrics.reached),
        "score": f"{b.score:.2f}", "failure": b.failure,
        "distance_penalty": f"{b.distance_penalty:.2f}", "time_penalty": f"{b.time_penalty:.2f}",
        "collision_penalty": f"{b.collision_penalty:.2f}",
        "optimal_distance_m": f"{path.optimal_distance:.3f}", "success": _yes(b.success),
        "spl": f"{spl(success=b.success, distance=metrics.distance, optimal_distance=path.optimal_distance):.4f}",  # noqa: E501
        "barn_metric_2x": f"{barn[0]:.4f}", "barn_metric_4x": f"{barn[1]:.4f}",
        "steps": str(metrics.steps),
        "return": "" if episode_return is None else f"{episode_return:.4f}",
    }


def write_csv(path: str | Path, rows: Sequence[Row]) -> None:
    """Write rows (COLUMNS order) atomically."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_text(path, buffer.getvalue())


def read_csv(path: str | Path) -> list[Row]:
    """Read a results.csv; its header must be COLUMNS.

    Raises:
        ConfigError: missing file or another header.
    """
    file = Path(path)
    try:
        with file.open(newline="", encoding="utf-8") as handle:
            reader = csv.DictReader(handle)
            rows = list(reader)
            header = tuple(reader.fieldnames or ())
    except FileNotFoundError as err:
        msg = "file not found"
        raise ConfigError(msg, where=file) from err
    if header != COLUMNS:
        msg = f"expected columns {list(COLUMNS)}, got {list(header)}"
        raise ConfigError(msg, where=file, field="header")
    return rows


def summary(rows: Sequence[Row]) -> dict[str, tuple[float, float]]:
    """Mean and sample SD of time, distance, collisions and score over all rows (Table 4.8)."""
    out = {}
    for key in ("time_s", "distance_m", "collisions", "score", "spl", "barn_metric_2x"):
        values = np.array([float(r[key]) for r in rows])
        sd = float(values.std(ddof=1)) if len(values) > 1 else math.nan
        out[key] = (float(values.mean()) if len(values) else math.nan, sd)
    out["success"] = (float(np.mean([r["success"] == "yes" for r in rows])), math.nan)
    return out


_SUMMARY_LABELS = {"time_s": "Average Time (s)", "distance_m": "Average Distance (m)",
                   "collisions": "Average Collisions", "score": "Average Navigation Metric (%)",
                   "spl": "SPL", "barn_metric_2x": "BARN metric (2x clip)",
                   "success": "Success rate"}


def results_markdown(rows: Sequence[Row], title: str, settings: str) -> str:
    """Tables shaped like thesis Tables 4.2 (per run), 4.4/4.6 (score, reason) and 4.8."""
    multi = len({r["run"] for r in rows}) > 1
    run_col = "Run | " if multi else ""
    run_sep = "---|" if multi else ""
    lines = [f"# {title}", "", settings, "", "## Runs (Tables 4.2 / 4.6)", "",
             f"| Path | {run_col}Time (s) | Distance (m) | Collisions | Goal Reached | "
             "Metric (%) | Reason for Score |",
             f"|---|{run_sep}---|---|---|---|---|---|"]
    for r in rows:
        run = f"{r['run']} | " if multi else ""
        lines.append(f"| {r['path']} | {run}{r['time_s']} | {r['distance_m']} | "
                     f"{r['collisions']} | {r['reached'].capitalize()} | {r['score']} | "
                     f"{_reason(r)} |")
    lines += ["", "## Summary (Table 4.8, mean ± SD over all runs)", "",
              "| Metric | Mean ± SD |", "|---|---|"]
    for key, (mean, sd) in summary(rows).items():
        cell = success_with_ci(rows) if key == "success" else _mean_sd(mean, sd)  # Wilson CI
        lines.append(f"| {_SUMMARY_LABELS[key]} | {cell} |")
    if multi:
        lines += ["", "## Per path (mean ± SD over runs)", "",
                  "| Path | Time (s) | Distance (m) | Collisions | Metric (%) | Success |",
                  "|---|---|---|---|---|---|"]
        for name in dict.fromkeys(r["path"] for r in rows):
            s = summary([r for r in rows if r["path"] == name])
            lines.append(f"| {name} | {_mean_sd(*s['time_s'])} | {_mean_sd(*s['distance_m'])} "
                         f"| {_mean_sd(*s['collisions'])} | {_mean_sd(*s['score'])} | "
                         f"{s['success'][0]:.0%} |")
    return "\n".join(lines) + "\n"


def compare_markdown(results: Sequence[Sequence[Row]], labels: Sequence[str]) -> str:
    """Side-by-side per-path table and a Table 4.8-shaped summary for several result sets."""
    head = " | ".join(f"{lab}: time / dist / coll / metric" for lab in labels)
    lines = ["# Comparison: " + " vs ".join(labels), "", f"| Path | {head} |",
             "|---|" + "---|" * len(labels)]
    names = list(dict.fromkeys(r["path"] for rows in results for r in rows))
    for name in names:
        cells = []
        for rows in results:
            s = summary([r for r in rows if r["path"] == name])
            cells.append(f"{s['time_s'][0]:.2f} / {s['distance_m'][0]:.2f} / "
                         f"{s['collisions'][0]:.2f} / {s['score'][0]:.2f}")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines += ["", "## Summary (mean ± SD, Table 4.8)", "",
              "| Metric | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
    sums = [summary(rows) for rows in results]
    for key, label in _SUMMARY_LABELS.items():
        cells = [success_with_ci(rows) if key == "success" else _mean_sd(*s[key])  # Wilson CI
                 for rows, s in zip(results, sums, strict=True)]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _reason(row: Row) -> str:
    if row["failure"]:
        return row["failure"]
    parts = [f"{name} -{row[key]}" for name, key in (
        ("distance", "distance_penalty"), ("time", "time_penalty"),
        ("collisions", "collision_penalty")) if float(row[key]) > 0]
    return ", ".join(parts) if parts else "no penalty"


def _mean_sd(mean: float, sd: float) -> str:
    if math.isnan(sd):
        return f"{mean:.2f}"
    return f"{mean:.2f} ± {sd:.2f}"


def _yes(flag: bool) -> str:
    return "yes" if flag else "no"
