"""``robustness``: how much each sim-to-real imperfection costs a policy (issue 16's benchmark).

Each model drives every test path once per run at every *level* of every imperfection, one
imperfection at a time (the others perfect), and under the named presets. A level fixes that
parameter (``lidar.dropout=0.1``) through the env's ``domain_randomization``; the runs go through
the one evaluation runner (:func:`~.runner.make_eval_env` + :func:`~.runner.run_path`, as
``evaluate``), are scored by :func:`~.results.result_row` and counted with Wilson 95 %
intervals (:mod:`~.statistics`).

Every cell uses the same reset seeds (``seed + run``), so models and levels see the same tasks
and, where a preset draws ranges, the same draws (common random numbers: a difference between
two cells is the imperfection's, not the dice's). The perfect level is driven once per model and
shared by every parameter's sweep.

Output in ``--out``:

* ``robustness.csv``: model, parameter, level, runs, success, ci_lo, ci_hi, score_mean (one row
  per model and cell; the perfect level appears under every parameter);
* ``robustness.md``: one table per parameter, and where each model first drops below 90 % of
  its clean success;
* ``robustness.png``: one panel per parameter, success (solid, with its interval) and mean
  navigation score (dashed) against the level, one colour per model;
* ``runs.csv``: every run's results.csv row with model, parameter and level in front;
* ``preset_<name>/<model>/``: the full result directory (``write_result_dir``: tables and
  trajectory figures) of each preset, the runs a reader wants to look at.
"""

from __future__ import annotations

import contextlib
import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from functools import partial
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # the backend before pyplot is imported
import matplotlib.pyplot as plt
import numpy as np

from ros_jackal_ext.atomic import atomic_savefig, atomic_write_text
from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.envs.motion_control import MotionControlContinuousLaser
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.path_sets import load_paths
from ros_jackal_ext.evaluation.results import Row, result_row, write_csv, write_result_dir
from ros_jackal_ext.evaluation.runner import Tap, driver_backend, make_eval_env, run_path
from ros_jackal_ext.evaluation.score import RunRecord, preset
from ros_jackal_ext.evaluation.statistics import wilson_interval
from ros_jackal_ext.evaluation.sweep import check_jobs, run_jobs
from ros_jackal_ext.navigation.dwa import Driver, load_driver
from ros_jackal_ext.navigation.stack import NavigationStack
from ros_jackal_ext.sim.randomization import (
    PRESETS,
    DomainRandomization,
    apply_overrides,
    parameter_default,
    parameter_doc,
    parameter_keys,
    parse_randomization,
)

__all__ = ["COLUMNS", "DEFAULT_LEVELS", "RobustnessSettings", "parse_levels", "robustness"]

COLUMNS = ("model", "parameter", "level", "runs", "success", "ci_lo", "ci_hi", "score_mean")

_DEG = math.pi / 180.0
DEFAULT_LEVELS: dict[str, tuple[float, ...]] = {
    "lidar.noise_std": (0.0, 0.01, 0.03, 0.1, 0.3),
    "lidar.noise_range": (0.0, 0.01, 0.03, 0.1),
    "lidar.dropout": (0.0, 0.02, 0.1, 0.3, 0.6),
    "lidar.spurious": (0.0, 0.005, 0.02, 0.1),
    "lidar.yaw_offset": (0.0, 1 * _DEG, 3 * _DEG, 10 * _DEG),
    "lidar.scan_every": (1, 2, 3, 5),
    "odometry.drift_xy": (0.0, 0.02, 0.1, 0.3),
    "odometry.drift_yaw": (0.0, 1 * _DEG, 5 * _DEG, 15 * _DEG),
    "actuation.latency": (0, 1, 2, 4),
    "actuation.tau": (0.0, 0.1, 0.3, 1.0),
    "actuation.accel_scale": (1.0, 0.5, 0.2, 0.05),
    "actuation.slip": (0.0, 0.1, 0.3, 0.6),
    "timing.jitter": (0.0, 0.1, 0.3, 0.6),
}
"""The sweep: for each parameter its perfect value first, then the realistic level where the
realistic preset fixes one, then levels up to where a policy should break (units as
sim/randomization.py: m, probability, rad, control steps, s, factor, fraction)."""

PRESET_PARAMETER = "preset"


@dataclass(frozen=True)
class RobustnessSettings:
    """What ``ros_jackal_ext robustness`` was asked for."""

    models: tuple[str, ...]
    paths: Path
    out: Path
    levels: dict[str, tuple[float, ...]] | None = None
    """Parameter -> levels (None: :data:`DEFAULT_LEVELS`); the perfect level is added."""
    presets: tuple[str, ...] = ("mild", "realistic", "harsh")
    runs: int = 1
    seed: int = 0
    score_preset: str = "thesis"
    backend: str = "sim"
    progress: Callable[[str], None] | None = None
    """Called with one line per finished cell (None: silent)."""
    jobs: int = 1
    """``--jobs``: worker processes the runs are spread over (results do not depend on it)."""


@dataclass(frozen=True)
class _Cell:
    parameter: str
    level: str
    randomization: DomainRandomization


_Job = tuple[str, int, int, int]
"""(model label, cell index, path index, run): one run of the sweep."""


class _RobustnessDriver:
    """What drives a sweep's runs in one process: the models, one backend, the env of a cell.

    A cell's env and stack are built when its first run comes and kept while its runs follow
    (one process gets them in order); every run resets both with its own seed.
    """

    def __init__(self, settings: RobustnessSettings,
                 policies: Mapping[str, Driver] | None = None) -> None:
        self.settings = settings
        self.cells = _cells(settings)
        self.score = preset(settings.score_preset)
        self.paths = load_paths(settings.paths).paths
        self.policies = policies if policies is not None else {
            _label(m, settings.models): load_driver(m) for m in settings.models}
        periods = sorted({p.time_step for p in self.policies.values()})
        self.backend = driver_backend(settings.backend, periods[0])
        self.success_radius = EnvConfig().success_radius
        self.current: tuple[tuple[str, int], MotionControlContinuousLaser, Tap,
                            NavigationStack] | None = None

    def run(self, job: _Job) -> RunRecord:
        """One run of a path in a model's cell."""
        label, k, path, run = job
        if self.current is None or self.current[0] != (label, k):
            self._close_env()
            policy = self.policies[label]
            env, tap = make_eval_env(
                self.backend, self.score, policy.time_step,
                domain_randomization=self.cells[k].randomization.as_dict() or None)
            self.current = ((label, k), env, tap, NavigationStack(policy, env.config))
        _, env, tap, stack = self.current
        return run_path(env, tap, stack, self.paths[path], run, self.score,
                        seed=self.settings.seed + run, success_radius=self.success_radius)

    def _close_env(self) -> None:
        if self.current is not None:
            self.current[1].close()
            self.current = None

    def close(self) -> None:
        """Close the cell's env and the backend."""
        try:
            self._close_env()
        finally:
            self.backend.close()


def robustness(settings: RobustnessSettings) -> list[dict[str, str]]:
    """Run the sweep (module docstring) and write ``settings.out``; returns the CSV rows.

    With ``settings.jobs`` > 1 the runs are spread over worker processes
    (:mod:`~ros_jackal_ext.evaluation.sweep`); the cells are still summed up, reported and
    written in their order, so every file is the same as with one.

    Raises:
        ConfigError: an unknown parameter, preset or level (named), no model, a bad path file
            or model.
    """
    if not settings.models:
        msg = "expected at least one --model, got none"
        raise ConfigError(msg, where="robustness", field="--model")
    if settings.runs < 1:
        msg = f"expected an integer >= 1, got {settings.runs}"
        raise ConfigError(msg, where="robustness", field="--runs")
    check_jobs(settings.jobs, settings.backend, "robustness")
    cells = _cells(settings)
    score = preset(settings.score_preset)
    path_set = load_paths(settings.paths)
    policies = {_label(m, settings.models): load_driver(m) for m in settings.models}
    periods = sorted({p.time_step for p in policies.values()})
    if settings.backend == "ros" and len(periods) > 1:  # one sim node, one lock-step period
        msg = f"expected models of one control period with --backend ros, got {periods} s"
        raise ConfigError(msg, where="robustness", field="--model")
    out = Path(settings.out)
    # every model's cells in order; the perfect level is driven once per model (its first)
    order = [(label, k) for label in policies for k in range(len(cells))]
    first_clean = next((k for k, cell in enumerate(cells) if not cell.randomization.enabled),
                       None)
    driven = {k for k, cell in enumerate(cells) if cell.randomization.enabled or k == first_clean}
    jobs: list[_Job] = [(label, k, i, run) for label in policies for k in sorted(driven)
                        for i in range(len(path_set.paths)) for run in range(settings.runs)]
    make: Callable[[], _RobustnessDriver] = (
        partial(_RobustnessDriver, replace(settings, progress=None)) if settings.jobs > 1
        else partial(_RobustnessDriver, settings, policies))
    finished: dict[_Job, RunRecord] = {}
    table: list[dict[str, str]] = []
    runs: list[Row] = []
    presets: dict[tuple[str, str], list[RunRecord]] = {}
    clean: dict[str, tuple[list[RunRecord], list[Row]]] = {}
    started = time.monotonic()

    def cell_done(label: str, k: int) -> bool:
        if k not in driven:
            return label in clean
        return all((label, k, i, run) in finished for i in range(len(path_set.paths))
                   for run in range(settings.runs))

    def summarise(label: str, k: int) -> None:
        cell = cells[k]
        if k not in driven:
            records, rows = clean[label]  # the perfect level: driven once per model
        else:
            records = [finished.pop((label, k, i, run)) for i in range(len(path_set.paths))
                       for run in range(settings.runs)]
            rows = [result_row(r.path, r.run, r.metrics, score, r.episode_return)
                    for r in records]
            if not cell.randomization.enabled:
                clean[label] = (records, rows)
        if cell.parameter == PRESET_PARAMETER:
            presets[(cell.level, label)] = records
        table.append(_summary(label, cell, rows))
        runs.extend({"model": label, "parameter": cell.parameter, "level": cell.level, **row}
                    for row in rows)
        if settings.progress is not None:
            last = table[-1]
            settings.progress(
                f"[{len(table)}/{len(cells) * len(policies)} "
                f"{time.monotonic() - started:.0f} s] {label} {cell.parameter}="
                f"{cell.level}: success {float(last['success']):.3f} "
                f"[{last['ci_lo']}, {last['ci_hi']}], score {last['score_mean']}"
                + (" (shared clean runs)" if k and not cell.randomization.enabled else ""))

    def drain() -> None:  # the cells in their order, each once all its runs are in
        while len(table) < len(order) and cell_done(*order[len(table)]):
            summarise(*order[len(table)])

    with contextlib.closing(run_jobs(jobs, make, settings.jobs)) as results:
        for job, record in results:
            finished[job] = record
            drain()
    drain()
    out.mkdir(parents=True, exist_ok=True)
    write_csv(out / "robustness.csv", table, COLUMNS)
    write_csv(out / "runs.csv", runs, tuple(runs[0]) if runs else COLUMNS[:3])
    meta = {"paths": str(Path(settings.paths).resolve()), "models": list(settings.models),
            "runs": settings.runs, "seed": settings.seed, "preset": settings.score_preset,
            "backend": settings.backend}
    atomic_write_text(out / "robustness.md", _markdown(table, list(policies), meta))
    _plot(out / "robustness.png", table, list(policies))
    for (name, label), records in presets.items():
        write_result_dir(records, out / f"preset_{name}" / label, paths=path_set, score=score,
                         meta={**meta, "model": label, "perturb": name, "label": label,
                               "source": "live"},
                         title=f"Robustness: {label} under the {name} preset",
                         figure_order="score")
    return table


# -- the grid ---------------------------------------------------------------------------------

def _cells(settings: RobustnessSettings) -> list[_Cell]:
    levels = DEFAULT_LEVELS if settings.levels is None else settings.levels
    cells: list[_Cell] = []
    for key, values in levels.items():
        if key not in DEFAULT_LEVELS:
            msg = f"expected one of {', '.join(DEFAULT_LEVELS)}, got {key!r}"
            if key in parameter_keys():
                msg = f"{key} is not swept on its own (it shapes another); {msg}"
            raise ConfigError(msg, where="robustness", field="--levels")
        perfect = parameter_default(key)
        ordered = [perfect, *(v for v in values if v != perfect)]
        for value in ordered:
            dr = apply_overrides(DomainRandomization(), {key: value},
                                 where=f"robustness --levels {key}")
            cells.append(_Cell(key, _format_level(value), dr))
    for name in settings.presets:
        if name not in PRESETS:
            msg = f"expected presets among {', '.join(PRESETS)}, got {name!r}"
            raise ConfigError(msg, where="robustness", field="--presets")
    names = ["none", *(n for n in settings.presets if n != "none")] if settings.presets else []
    cells.extend(_Cell(PRESET_PARAMETER, n, parse_randomization(n)) for n in names)
    return cells  # each sweep and the presets start at the perfect level, driven once


def _format_level(value: float) -> str:
    return f"{value:g}"


def parse_levels(tokens: Sequence[str], quick: bool = False) -> dict[str, tuple[float, ...]]:
    """``--levels KEY=V1,V2 ...`` / ``--parameters`` / ``--quick`` -> the sweep's levels.

    Without tokens: :data:`DEFAULT_LEVELS` (with ``quick``, each parameter at its perfect value
    and its largest level only). Tokens name parameters alone (``lidar.dropout``: its default
    levels) or with levels (``lidar.dropout=0.1,0.5``).

    Raises:
        ConfigError: a malformed token or level (named).
    """
    out: dict[str, tuple[float, ...]] = {}
    for token in tokens:
        key, sep, text = token.partition("=")
        if key not in DEFAULT_LEVELS:
            msg = f"expected one of {', '.join(DEFAULT_LEVELS)}, got {key!r}"
            raise ConfigError(msg, where="robustness", field="--levels")
        if not sep:
            out[key] = DEFAULT_LEVELS[key]
            continue
        try:
            out[key] = tuple(float(v) for v in text.split(",") if v.strip())
        except ValueError as err:
            msg = f"expected KEY=V1,V2,... with numbers, got {token!r}"
            raise ConfigError(msg, where="robustness", field="--levels") from err
        if not out[key]:
            msg = f"expected at least one level, got {token!r}"
            raise ConfigError(msg, where="robustness", field="--levels")
    levels = out or dict(DEFAULT_LEVELS)
    if quick:
        levels = {k: (v[-1],) for k, v in levels.items()}
    return levels


# -- tables and figure --------------------------------------------------------------------------

def _label(model: str, models: Sequence[str]) -> str:
    """A model's name in the tables: its file stem (the full text when stems collide)."""
    stem = Path(model).name.removesuffix(".safetensors")
    stems = [Path(m).name.removesuffix(".safetensors") for m in models]
    return stem if stems.count(stem) == 1 else model


def _summary(label: str, cell: _Cell, rows: Sequence[Row]) -> dict[str, str]:
    wins = sum(row["success"] == "yes" for row in rows)
    lo, hi = wilson_interval(wins, len(rows))
    scores = [float(row["score"]) for row in rows]
    return {"model": label, "parameter": cell.parameter, "level": cell.level,
            "runs": str(len(rows)), "success": f"{wins / max(len(rows), 1):.4f}",
            "ci_lo": f"{lo:.4f}", "ci_hi": f"{hi:.4f}",
            "score_mean": f"{float(np.mean(scores)) if scores else math.nan:.2f}"}


def _parameters(table: Sequence[dict[str, str]]) -> list[str]:
    return list(dict.fromkeys(row["parameter"] for row in table))


BREAK_FRACTION = 0.9
"""A model "breaks" at the first level whose success is below this share of its clean one."""


def _markdown(table: Sequence[dict[str, str]], models: Sequence[str], meta: dict[str, Any]
              ) -> str:
    lines = ["# Robustness to sim-to-real imperfections", "",
             ", ".join(f"{k}: {v}" for k, v in meta.items()), "",
             "Success with its 95 % Wilson interval and mean navigation score, one imperfection "
             "at a time (the others perfect), then the presets (sim/randomization.py).", ""]
    for parameter in _parameters(table):
        rows = [r for r in table if r["parameter"] == parameter]
        levels = list(dict.fromkeys(r["level"] for r in rows))
        lines += [f"## {parameter}", "", "| level | " + " | ".join(
            f"{m} success [95 % CI] | {m} score" for m in models) + " |",
            "|---" * (1 + 2 * len(models)) + "|"]
        for level in levels:
            cells = []
            for m in models:
                hit = [r for r in rows if r["model"] == m and r["level"] == level]
                if not hit:
                    cells += ["", ""]
                    continue
                r = hit[0]
                cells += [f"{100 * float(r['success']):.1f} % [{100 * float(r['ci_lo']):.1f}, "
                          f"{100 * float(r['ci_hi']):.1f}]", r["score_mean"]]
            lines.append(f"| {level} | " + " | ".join(cells) + " |")
        lines.append("")
    lines += [f"## Where each model breaks (success < {BREAK_FRACTION:.0%} of its clean success)",
              "", "| parameter | " + " | ".join(models) + " |",
              "|---" * (1 + len(models)) + "|"]
    for parameter in _parameters(table):
        cells = []
        for m in models:
            rows = [r for r in table if r["parameter"] == parameter and r["model"] == m]
            clean = float(rows[0]["success"]) if rows else math.nan
            broken = [r["level"] for r in rows[1:]
                      if float(r["success"]) < BREAK_FRACTION * clean]
            cells.append(broken[0] if broken else "not within the sweep")
        lines.append(f"| {parameter} | " + " | ".join(cells) + " |")
    lines += ["", *_retention(table, models), *_versus(table, models)]
    return "\n".join(lines) + "\n"


def _cell(table: Sequence[dict[str, str]], model: str, parameter: str, level: str
          ) -> dict[str, str] | None:
    hit = [r for r in table if (r["model"], r["parameter"], r["level"]) == (model, parameter,
                                                                           level)]
    return hit[0] if hit else None


def _retention(table: Sequence[dict[str, str]], models: Sequence[str]) -> list[str]:
    """Each model's success under each preset as a share of its own clean success."""
    presets = [r["level"] for r in table if r["parameter"] == PRESET_PARAMETER
               and r["model"] == models[0] and r["level"] != "none"]
    if not presets:
        return []
    lines = ["## Success kept under each preset (share of the model's clean success)", "",
             "| model | clean | " + " | ".join(presets) + " |",
             "|---" * (2 + len(presets)) + "|"]
    for m in models:
        clean = _cell(table, m, PRESET_PARAMETER, "none")
        base = float(clean["success"]) if clean else math.nan
        cells = []
        for name in presets:
            row = _cell(table, m, PRESET_PARAMETER, name)
            value = float(row["success"]) if row else math.nan
            kept = f"{100 * value / base:.1f} %" if base > 0 else "-"
            cells.append(f"{100 * value:.1f} % ({kept})")
        lines.append(f"| {m} | {100 * base:.1f} % | " + " | ".join(cells) + " |")
    return [*lines, ""]


def _versus(table: Sequence[dict[str, str]], models: Sequence[str]) -> list[str]:
    """Every other model against the first, cell by cell: below, overlap or above (95 % CIs).

    "below" means the model's interval lies wholly under the first model's; overlapping
    intervals count as "overlap" (issue 16's rule for "not below").
    """
    if len(models) < 2:
        return []
    first, others = models[0], models[1:]
    lines = [f"## Against {first} (95 % intervals: below, overlap or above)", "",
             "| parameter | level | " + " | ".join(others) + " |",
             "|---" * (2 + len(others)) + "|"]
    below = dict.fromkeys(others, 0)
    for parameter in _parameters(table):
        levels = dict.fromkeys(r["level"] for r in table if r["parameter"] == parameter)
        for level in levels:
            ref = _cell(table, first, parameter, level)
            if ref is None:
                continue
            cells = []
            for m in others:
                row = _cell(table, m, parameter, level)
                if row is None:
                    cells.append("")
                    continue
                if float(row["ci_hi"]) < float(ref["ci_lo"]):
                    verdict = "below"
                    below[m] += 1
                elif float(row["ci_lo"]) > float(ref["ci_hi"]):
                    verdict = "above"
                else:
                    verdict = "overlap"
                cells.append(f"{verdict} ({100 * float(row['success']):.0f} vs "
                             f"{100 * float(ref['success']):.0f} %)")
            lines.append(f"| {parameter} | {level} | " + " | ".join(cells) + " |")
    lines += ["", "Cells below " + first + ": " + ", ".join(f"{m} {n}" for m, n in
                                                         below.items()), ""]
    return lines


def _plot(path: Path, table: Sequence[dict[str, str]], models: Sequence[str]) -> None:
    parameters = _parameters(table)
    cols = min(4, max(1, len(parameters)))
    rows_n = math.ceil(len(parameters) / cols)
    fig, axes = plt.subplots(rows_n, cols, figsize=(4.2 * cols, 3.2 * rows_n), squeeze=False,
                             constrained_layout=True)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, parameter in zip(axes.flat, parameters, strict=False):
        rows = [r for r in table if r["parameter"] == parameter]
        levels = list(dict.fromkeys(r["level"] for r in rows))
        x = np.arange(len(levels))
        for color, model in zip(colors, models, strict=False):
            mine = {r["level"]: r for r in rows if r["model"] == model}
            at = [k for k, level in enumerate(levels) if level in mine]
            got = [mine[levels[k]] for k in at]
            success = np.array([100 * float(r["success"]) for r in got])
            lo = np.array([100 * float(r["ci_lo"]) for r in got])
            hi = np.array([100 * float(r["ci_hi"]) for r in got])
            ax.fill_between(x[at], lo, hi, color=color, alpha=0.15, lw=0)
            ax.plot(x[at], success, "o-", color=color, label=f"{model} success")
            ax.plot(x[at], [float(r["score_mean"]) for r in got], "s--", color=color,
                    alpha=0.8, ms=4, label=f"{model} score")
        ax.set_xticks(x, [_tick(parameter, level) for level in levels],
                      rotation=30 if parameter == PRESET_PARAMETER else 0, fontsize=8)
        ax.set_ylim(-3, 103)
        ax.set_title(parameter, fontsize=10)
        ax.set_xlabel(_unit_of(parameter), fontsize=8)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(parameters):]:
        ax.axis("off")
    axes.flat[0].set_ylabel("success (%, solid) / score (dashed)")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=max(2, 2 * len(models)),
               fontsize=8)
    fig.suptitle("Robustness: success (95 % CI band) and navigation score vs imperfection level")
    atomic_savefig(fig, path, dpi=110)
    plt.close(fig)


def _tick(parameter: str, level: str) -> str:
    """An axis label for a level: angles in degrees (the CSV keeps radians)."""
    if parameter != PRESET_PARAMETER and "(rad" in parameter_doc(parameter):
        return f"{math.degrees(float(level)):.3g}°"
    return level


def _unit_of(parameter: str) -> str:
    if parameter == PRESET_PARAMETER:
        return "domain-randomization preset"
    doc = parameter_doc(parameter)
    return doc.replace("(rad", "(ticks in deg; rad") if "(rad" in doc else doc
