"""Learning curves from TensorBoard event files: success and collision rate of training runs.

The figure follows thesis figures 3.3 and 3.4 (success rate and collision rate of the 300-episode
window against training steps). Runs of one config (``runs/<config>/seed_<N>/logs``) form one
group, drawn as the mean with a +-1 SD band over seeds on a common grid, so a figure compares
configs rather than lucky seeds. The x axis is env steps, wall time (``train/Wall_time``: training
seconds, resumed parts added up), or both side by side.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # the backend before pyplot is imported
import matplotlib.pyplot as plt
import numpy as np
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from ros_jackal_ext.atomic import atomic_savefig
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.training.learner import SUCCESS_THRESHOLDS

__all__ = ["RunGroup", "group_runs", "load_scalar", "load_scalars", "plot_curves",
           "run_label", "steps_to_reach", "threshold_rows"]

PANELS = (("train/Success", "success rate"), ("train/Collision", "collision rate"))
WALL_TAG = "train/Wall_time"
AXES = {"steps": ("environment steps (millions)", 1e6),
        "wall": ("wall time (minutes, training only)", 60.0)}


def load_scalars(logdir: str | Path,
                 tags: Sequence[str]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """(steps, values) of each scalar tag in a run's event files, sorted by step.

    The event files are read once for all tags: a long run's log takes seconds to parse.

    Raises:
        ConfigError: no event files under ``logdir``, or none of them holds one of ``tags``.
    """
    folder = Path(logdir)
    if not any(folder.glob("events.out.tfevents.*")):
        msg = "expected TensorBoard event files (events.out.tfevents.*), got none"
        raise ConfigError(msg, where=folder)
    accumulator = EventAccumulator(str(folder), size_guidance={"scalars": 0})
    accumulator.Reload()
    out: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for tag in tags:
        if tag not in accumulator.Tags().get("scalars", []):
            msg = f"expected scalar tag {tag!r}, got {accumulator.Tags()['scalars']}"
            raise ConfigError(msg, where=folder, field="tags")
        events = sorted((e.step, e.value) for e in accumulator.Scalars(tag))
        out[tag] = (np.array([s for s, _ in events], dtype=np.int64),
                    np.array([v for _, v in events], dtype=np.float64))
    return out


def load_scalar(logdir: str | Path, tag: str) -> tuple[np.ndarray, np.ndarray]:
    """(steps, values) of one scalar tag (see load_scalars)."""
    return load_scalars(logdir, [tag])[tag]


def steps_to_reach(logdir: str | Path, threshold: float, tag: str = "train/Success") -> int | None:
    """The first logged env step at which ``tag`` is at least ``threshold`` (None: never)."""
    steps, values = load_scalar(logdir, tag)
    hits = np.flatnonzero(values >= threshold - 1e-6)  # events store float32: 270/300 < 0.9
    return int(steps[hits[0]]) if hits.size else None


def run_label(logdir: str | Path) -> str:
    """The config name of a run folder laid out as ``<config>/seed_<N>/logs`` (or its name).

    ``runs/td3_extended/seed_3/logs`` -> ``td3_extended``; ``runs/x/logs`` -> ``x``.
    """
    parts = [p for p in Path(logdir).resolve().parts if p not in ("logs", "")]
    if len(parts) >= 2 and parts[-1].startswith("seed_"):
        return parts[-2]
    return parts[-1] if parts else str(logdir)


@dataclass(frozen=True)
class RunGroup:
    """Runs drawn as one curve (one config, several seeds)."""

    label: str
    logdirs: tuple[Path, ...]


def group_runs(logdirs: Sequence[str | Path], labels: Sequence[str] | None = None
               ) -> list[RunGroup]:
    """Group run folders by config name, in order of first appearance.

    A folder holding ``seed_*/logs`` sub-folders (``runs/<config>``) stands for all its seeds.
    ``labels``, if given, names the groups in order (one label per group).
    """
    expanded: list[Path] = []
    for given in logdirs:
        folder = Path(given)
        seeds = sorted(folder.glob("seed_*/logs"), key=lambda p: _seed_number(p.parent.name))
        expanded.extend(seeds or [folder])
    order: dict[str, list[Path]] = {}
    for folder in expanded:
        order.setdefault(run_label(folder), []).append(folder)
    groups = [RunGroup(label, tuple(dirs)) for label, dirs in order.items()]
    if labels is not None:
        if len(labels) != len(groups):
            msg = (f"expected {len(groups)} labels (one per config: "
                   f"{', '.join(g.label for g in groups)}), got {len(labels)}")
            raise ConfigError(msg, where="plot-curves", field="--labels")
        groups = [RunGroup(name, g.logdirs) for name, g in zip(labels, groups, strict=True)]
    return groups


def _seed_number(name: str) -> int:
    tail = name.removeprefix("seed_")
    return int(tail) if tail.isdigit() else 0


def _curves(logdir: Path, axis: str) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Each panel's (x, value) for one run; x in the axis's units (steps or seconds)."""
    tags = [tag for tag, _ in PANELS]
    if axis == "steps":
        return load_scalars(logdir, tags)
    curves = load_scalars(logdir, [*tags, WALL_TAG])
    wall_steps, wall = curves[WALL_TAG]
    out = {}
    for tag in tags:
        steps, values = curves[tag]
        out[tag] = (np.interp(steps, wall_steps, wall), values)
    return out


def _band(runs: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, ...]:
    """Mean and SD of several runs on a common x grid (up to the shortest run's end)."""
    end = min(x[-1] for x, _ in runs)
    grid = np.linspace(max(x[0] for x, _ in runs), end, 200)
    stacked = np.stack([np.interp(grid, x, y) for x, y in runs])
    return grid, stacked.mean(axis=0), stacked.std(axis=0, ddof=1)  # sample SD over seeds


def plot_curves(logdirs: Sequence[str | Path], output: str | Path,
                labels: Sequence[str] | None = None, threshold: float = 0.9,
                axes: Sequence[str] = ("steps",)) -> Path:
    """Draw success and collision rate of each config group into a PNG.

    Args:
        logdirs: run log directories (each with event files), or ``runs/<config>`` folders.
        output: PNG path.
        labels: one legend entry per group (default: the config names).
        threshold: success level drawn as a dashed line (thesis: 90%).
        axes: x axes, one row of panels each: ``steps`` and/or ``wall``.

    Returns:
        The written PNG path.
    """
    unknown = [a for a in axes if a not in AXES]
    if unknown or not axes:
        msg = f"expected x axes from {sorted(AXES)}, got {list(axes)}"
        raise ConfigError(msg, where="plot-curves", field="--x")
    groups = group_runs(logdirs, labels)
    fig, grid = plt.subplots(len(axes), 2, figsize=(11, 4 * len(axes)), squeeze=False,
                             constrained_layout=True)
    for row, axis in zip(grid, axes, strict=True):
        xlabel, scale = AXES[axis]
        for color, group in enumerate(groups):
            runs = [_curves(d, axis) for d in group.logdirs]
            seeds = f" ({len(runs)} seeds, mean ± SD)" if len(runs) > 1 else ""
            for ax, (tag, _) in zip(row, PANELS, strict=True):
                if len(runs) == 1:
                    x, y = runs[0][tag]
                    ax.plot(x / scale, y, color=f"C{color}", linewidth=1.4,
                            label=group.label + seeds)
                    continue
                x, mean, sd = _band([r[tag] for r in runs])
                ax.plot(x / scale, mean, color=f"C{color}", linewidth=1.4,
                        label=group.label + seeds)
                ax.fill_between(x / scale, mean - sd, mean + sd, color=f"C{color}", alpha=0.2)
        for ax, (_, title) in zip(row, PANELS, strict=True):
            ax.set_xlabel(xlabel)
            ax.set_ylabel(f"{title} (rolling window)")
            ax.set_title(f"{title.capitalize()} against {axis.replace('wall', 'wall time')}")
            ax.set_ylim(-0.02, 1.02)
            ax.grid(alpha=0.3)
        row[0].axhline(threshold, color="grey", linestyle="--", linewidth=1,
                       label=f"{threshold:.0%} success")
        row[0].legend(loc="lower right", fontsize=8)  # success rises: the bottom right is empty
        row[1].legend(loc="upper right", fontsize=8)
    out = Path(output)
    atomic_savefig(fig, out, format="png", dpi=120)
    plt.close(fig)
    return out


def _thresholds(logdir: Path) -> dict[str, dict[str, float] | None]:
    """First crossings of each success level, by env steps and wall seconds.

    The learner's record in progress.json; for runs from before it kept one, read off the logged
    curve (wall time only if ``train/Wall_time`` was logged).
    """
    try:
        data = json.loads((logdir / "progress.json").read_text(encoding="utf-8"))
        recorded = data["thresholds"]
        if isinstance(recorded, dict):
            return recorded
    except (OSError, ValueError, KeyError, TypeError):
        pass
    curves = load_scalars(logdir, ["train/Success"])
    try:
        wall: tuple[np.ndarray, np.ndarray] | None = load_scalar(logdir, WALL_TAG)
    except ConfigError:
        wall = None
    out: dict[str, dict[str, float] | None] = {}
    steps, values = curves["train/Success"]
    for level in SUCCESS_THRESHOLDS:
        hits = np.flatnonzero(values >= level - 1e-6)  # events store float32: 270/300 < 0.9
        if not hits.size:
            out[str(level)] = None
            continue
        step = float(steps[hits[0]])
        seconds = float(np.interp(step, *wall)) if wall is not None else float("nan")
        out[str(level)] = {"env_steps": step, "wall_s": seconds}
    return out


def threshold_rows(groups: Sequence[RunGroup]) -> list[dict[str, str]]:
    """Per group and success level: env steps and wall minutes to the first crossing.

    Cells read ``mean ± SD (n/N)`` over the seeds that reached the level (n of N runs).
    """
    rows = []
    for group in groups:
        per_run = [_thresholds(d) for d in group.logdirs]
        levels = sorted({level for t in per_run for level in t}, key=float)
        for level in levels:
            reached = [r for t in per_run if (r := t.get(level)) is not None]
            row = {"config": group.label, "success": f"{float(level):.0%}"}
            for key, unit, scale in (("env_steps", "steps", 1e3), ("wall_s", "min", 60.0)):
                values = np.array([r[key] for r in reached], dtype=np.float64) / scale
                values = values[np.isfinite(values)]  # runs that did not log their wall time
                sd = values.std(ddof=1) if values.size > 1 else 0.0  # sample SD over seeds
                cell = f"{values.mean():.1f} ± {sd:.1f}" if values.size else "-"
                suffix = "k" if unit == "steps" else ""
                row[unit] = f"{cell}{suffix if values.size else ''} ({values.size}/{len(per_run)})"
            rows.append(row)
    return rows
