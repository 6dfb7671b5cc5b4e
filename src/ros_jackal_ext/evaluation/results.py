"""The result directory: written by ``evaluate`` and ``analyze``, read by ``compare``.

One writer, :func:`write_result_dir`, turns finished runs (:class:`~.metrics.RunRecord`, live or
from bags) into:

* ``DIR/results.csv``: one row per run (:data:`COLUMNS`);
* ``DIR/results.md``: tables shaped like thesis Tables 4.2-4.8;
* ``DIR/<path>.png``: one trajectory figure per path, and ``DIR/paths.png`` (all pairs, like
  Fig. 4.1) when they share one world;
* ``DIR/trajectories.npz``: every run's trajectory, collision points and last plan (no pickle);
* ``DIR/meta.json``: which path file, preset and settings produced them, so ``compare`` can
  redraw the worlds.

A protocol with its own columns (``barn``) passes ``extra``: per-run columns after
:data:`COLUMNS` (a key of COLUMNS replaces that value instead, as BARN's ``success``), read back
by :func:`read_csv` like the rest.

Rows are formatted strings (fixed decimals) so that a live run and the analysis of its bag write
byte-identical metric columns. ``return`` is empty for rows recomputed from bags (a bag holds no
rewards). SD is the sample standard deviation (ddof = 1), which reproduces Table 4.8's time,
distance and collision columns from Tables 4.6/4.7 (its metric SDs, 31.25 and 20.41, do not
follow from the tables' own rows: those give 31.43 and 31.66).

``compare``: result directories side by side (extended vs not, with vs without the planner).
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ros_jackal_ext.atomic import atomic_write_bytes, atomic_write_text
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.path_sets import PathSet, TestPath, load_paths, optimal_paths
from ros_jackal_ext.evaluation.plots import RunTrace, plot_comparison, plot_path, plot_path_set
from ros_jackal_ext.evaluation.score import (
    BARN_CLIP_ICRA2022,
    BARN_CLIP_LATER,
    RunMetrics,
    RunRecord,
    ScoreConfig,
    barn_metric,
    navigation_score,
    spl,
)
from ros_jackal_ext.evaluation.statistics import paired_tests_markdown, success_with_ci
from ros_jackal_ext.paths import resolve_world
from ros_jackal_ext.sim.geometry import World
from ros_jackal_ext.sim.sdf import load_world

__all__ = ["COLUMNS", "DYNAMIC_COLUMNS", "ResultDir", "Row", "collision_split", "compare",
           "compare_markdown", "read_csv", "read_result_dir", "result_row", "results_markdown",
           "summary", "worlds_of", "write_csv", "write_result_dir"]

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


DYNAMIC_COLUMNS = ("collisions_static", "collisions_dynamic")
"""Columns after COLUMNS of a result set with moving obstacles (issue 15)."""


def collision_split(metrics: RunMetrics) -> Row:
    """``collisions`` split into static and moving-obstacle contacts (a static run: all static)."""
    dynamic = metrics.collisions_dynamic or 0
    return {"collisions_static": str(metrics.collisions - dynamic),
            "collisions_dynamic": str(dynamic)}


def write_csv(path: str | Path, rows: Sequence[Mapping[str, str]],
              columns: Sequence[str] | None = None) -> None:
    """Write rows atomically, in ``columns`` order.

    Default columns: COLUMNS, then any extra columns of the first row (results.csv).
    """
    buffer = io.StringIO()
    if columns is None:
        columns = [*COLUMNS, *(k for k in rows[0] if k not in COLUMNS)] if rows else COLUMNS
    writer = csv.DictWriter(buffer, fieldnames=list(columns), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_text(path, buffer.getvalue())


def read_csv(path: str | Path) -> list[Row]:
    """Read a results.csv; its header must start with COLUMNS (a protocol may add columns).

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
    if header[:len(COLUMNS)] != COLUMNS:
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
    if rows and all(key in rows[0] for key in DYNAMIC_COLUMNS):  # runs with moving obstacles
        for key, label in zip(DYNAMIC_COLUMNS, ("Average Collisions, static obstacles",
                                                "Average Collisions, moving obstacles"),
                              strict=True):
            values = np.array([float(r[key]) for r in rows])
            sd = float(values.std(ddof=1)) if len(values) > 1 else math.nan
            lines.append(f"| {label} | {_mean_sd(float(values.mean()), sd)} |")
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


# -- the directory -------------------------------------------------------------------------------

_PARTS = ("trajectory", "collisions", "plan")


class ResultDir:
    """A loaded result directory: rows, traces per path, meta and its path set."""

    def __init__(self, rows: list[Row], traces: dict[str, list[RunTrace]], meta: dict[str, Any],
                 paths: PathSet) -> None:
        self.rows, self.traces, self.meta, self.paths = rows, traces, meta, paths


def worlds_of(paths: PathSet) -> dict[str, World]:
    """Every world the path set uses, loaded once."""
    return {w: load_world(resolve_world(w)) for w in dict.fromkeys(p.world for p in paths.paths)}


FIGURE_RUNS = 10
"""Most runs one path's figure draws when ``figure_order`` picks the worst."""


def write_result_dir(records: Sequence[RunRecord], out: str | Path, *, paths: PathSet,
                     score: ScoreConfig, meta: Mapping[str, Any], title: str,
                     extra: Sequence[Mapping[str, str]] | None = None,
                     figure_order: str | None = None, notes: str = "",
                     optimal: Mapping[str, np.ndarray] | None = None) -> list[Row]:
    """Write the whole result directory (see module docstring) for ``records``, in their order.

    Live runs and bag analyses both end here, so their directories differ only where their
    records do (a bag has no return).

    Args:
        records: the runs, in the order the tables list them.
        out: the directory (created if missing).
        paths: the path set the runs drove; figures are drawn for the paths with runs.
        score: the preset the rows are scored with.
        meta: settings written to meta.json and the head of results.md (``paths`` and
            ``label`` are read back by ``compare``).
        title: the heading of results.md.
        extra: per record, columns added after COLUMNS (a COLUMNS key replaces that value);
            a protocol's own numbers (``barn``) without a second writer.
        figure_order: a column; each figure then draws its path's runs lowest value (worst)
            first, at most FIGURE_RUNS of them, so many runs stay readable.
        notes: Markdown appended to results.md (a protocol's own summary tables).
        optimal: per path name, the reference path to draw as "optimal path" (default: the
            visibility graph's, sim.optimal).

    Returns:
        The CSV rows, one per record.
    """
    rows = [result_row(r.path, r.run, r.metrics, score, r.episode_return) for r in records]
    if any(r.metrics.collisions_dynamic is not None for r in records):  # moving obstacles
        rows = [{**row, **collision_split(r.metrics)} for row, r in zip(rows, records,
                                                                          strict=True)]
    if extra is not None:
        rows = [{**row, **more} for row, more in zip(rows, extra, strict=True)]
    traces: dict[str, list[RunTrace]] = {}
    for r, row in zip(records, rows, strict=True):
        traces.setdefault(r.path.name, []).append(RunTrace(
            r.metrics.trajectory, r.metrics.collision_points, r.plan, float(row["score"])))
    directory = Path(out)
    directory.mkdir(parents=True, exist_ok=True)
    write_csv(directory / "results.csv", rows)
    settings = ", ".join(f"{k}: {v}" for k, v in meta.items())
    markdown = results_markdown(rows, title, settings)
    atomic_write_text(directory / "results.md", markdown + (f"\n{notes}" if notes else ""))
    arrays: dict[str, np.ndarray] = {}
    for name, runs in traces.items():
        for k, trace in enumerate(runs):
            for part in _PARTS:
                arrays[f"{name}__{k}__{part}"] = np.asarray(getattr(trace, part), dtype=np.float64)
            arrays[f"{name}__{k}__score"] = np.array(trace.score)
    buffer = io.BytesIO()
    np.savez(buffer, allow_pickle=False, **arrays)
    atomic_write_bytes(directory / "trajectories.npz", buffer.getvalue())
    atomic_write_text(directory / "meta.json", json.dumps(dict(meta), indent=2) + "\n")
    worlds = worlds_of(paths)
    best = dict(optimal) if optimal is not None else {
        p.name: o.points for p, o in zip(paths.paths, optimal_paths(paths), strict=True)}
    shown = dict(traces)
    if figure_order is not None:  # worst first, at most FIGURE_RUNS
        for name in shown:
            values = [float(row[figure_order]) for r, row in zip(records, rows, strict=True)
                      if r.path.name == name]
            order = sorted(range(len(values)), key=lambda k: values[k])[:FIGURE_RUNS]
            shown[name] = [traces[name][k] for k in order]
    tracks: dict[str, dict[str, np.ndarray]] = {}  # each path's first run's moving obstacles
    for r in records:
        tracks.setdefault(r.path.name, r.tracks)
    for path in paths.paths:
        if path.name in shown:
            plot_path(directory / f"{path.name}.png", worlds[path.world], path, best[path.name],
                      shown[path.name], label=str(meta.get("label", "run")),
                      tracks=tracks.get(path.name) or None)
    if len(worlds) == 1:  # an overview like Fig. 4.1 when all paths share one world
        (world,) = worlds.values()
        plot_path_set(directory / "paths.png", world, paths.paths, best)
    return rows


def read_result_dir(directory: str | Path) -> ResultDir:
    """Load a result directory written by :func:`write_result_dir`.

    Raises:
        ConfigError: a missing or malformed file (named).
    """
    root = Path(directory)
    rows = read_csv(root / "results.csv")
    try:
        meta = json.loads((root / "meta.json").read_text(encoding="utf-8"))
    except (FileNotFoundError, json.JSONDecodeError) as err:
        msg = f"expected a JSON object ({err})"
        raise ConfigError(msg, where=root / "meta.json") from err
    traces: dict[str, list[RunTrace]] = {}
    with np.load(root / "trajectories.npz", allow_pickle=False) as data:
        keys = sorted({k.rsplit("__", 1)[0] for k in data.files},
                      key=lambda k: int(k.rsplit("__", 1)[1]))
        for key in keys:
            name = key.rsplit("__", 1)[0]
            trajectory, collisions, plan = (data[f"{key}__{part}"] for part in _PARTS)
            trace = RunTrace(trajectory, collisions, plan, float(data[f"{key}__score"]))
            traces.setdefault(name, []).append(trace)
    return ResultDir(rows, traces, meta, load_paths(meta["paths"]))


# -- formatting helpers -------------------------------------------------------------------------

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


# --- compare -----------------------------------------------------------------------------------

def compare(dirs: Sequence[Path], labels: Sequence[str] | None = None,
            out: Path | None = None) -> Path:
    """Write ``compare.md`` and ``compare.png`` for ``dirs``; returns the output directory.

    Paths are matched by name; the figure shows the paths of the first directory.

    Raises:
        ConfigError: fewer than two directories, or labels that do not match them.
    """
    if len(dirs) < 2:
        msg = f"expected at least two result directories, got {len(dirs)}"
        raise ConfigError(msg, where="compare", field="dirs")
    results = [read_result_dir(d) for d in dirs]
    presets = {str(d): r.meta.get("preset") for r, d in zip(results, dirs, strict=True)}
    if len(set(presets.values())) > 1:  # one table of scores from two formulas would mislead
        msg = (f"expected result directories scored under one preset, got "
               f"{json.dumps(presets)}; rescore with analyze --preset or evaluate --preset")
        raise ConfigError(msg, where="compare", field="dirs")
    names = list(labels) if labels else [str(r.meta.get("label") or d.name)
                                         for r, d in zip(results, dirs, strict=True)]
    if len(names) != len(dirs) or len(set(names)) != len(names):
        msg = f"expected {len(dirs)} distinct labels, got {names}"
        raise ConfigError(msg, where="compare", field="--labels")
    target = out or dirs[0]
    target.mkdir(parents=True, exist_ok=True)
    tables = [r.rows for r in results]
    atomic_write_text(target / "compare.md",  # statistics: McNemar + Wilcoxon vs the first set
                      compare_markdown(tables, names) + "\n" + paired_tests_markdown(tables, names))
    first = results[0].paths
    shown = PathSet(tuple(p for p in first.paths if p.name in results[0].traces), first.world,
                    first.clearance)
    optimal = {p.name: o.points for p, o in zip(shown.paths, optimal_paths(shown), strict=True)}
    plot_comparison(target / "compare.png", worlds_of(shown), shown.paths, optimal,
                    {name: r.traces for name, r in zip(names, results, strict=True)})
    return target
