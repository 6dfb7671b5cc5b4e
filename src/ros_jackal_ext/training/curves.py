"""Learning curves from TensorBoard event files: success and collision rate against env steps.

The figure follows thesis figures 3.3 and 3.4 (success rate and collision rate of the 300-episode
window against training steps), with one line per run so several runs share one figure.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ros_jackal_ext.atomic import atomic_savefig
from ros_jackal_ext.errors import ConfigError

__all__ = ["load_scalar", "load_scalars", "plot_curves", "steps_to_reach"]

PANELS = (("train/Success", "success rate"), ("train/Collision", "collision rate"))


def load_scalars(logdir: str | Path,
                 tags: Sequence[str]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """(steps, values) of each scalar tag in a run's event files, sorted by step.

    The event files are read once for all tags: a long run's log takes seconds to parse.

    Raises:
        ConfigError: no event files under ``logdir``, or none of them holds one of ``tags``.
    """
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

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


def plot_curves(logdirs: Sequence[str | Path], output: str | Path,
                labels: Sequence[str] | None = None, threshold: float = 0.9) -> Path:
    """Draw success and collision rate against env steps for each run into a PNG.

    Args:
        logdirs: run log directories (each with event files).
        output: PNG path.
        labels: legend entries (default: the directory names).
        threshold: success level drawn as a dashed line (thesis: 90%).

    Returns:
        The written PNG path.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(labels) if labels else [Path(d).name or str(d) for d in logdirs]
    if len(names) != len(logdirs):
        msg = f"expected {len(logdirs)} labels (one per LOGDIR), got {len(names)}"
        raise ConfigError(msg, where="plot-curves", field="--labels")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
    for logdir, name in zip(logdirs, names, strict=True):
        curves = load_scalars(logdir, [tag for tag, _ in PANELS])
        for ax, (tag, _) in zip(axes, PANELS, strict=True):
            steps, values = curves[tag]
            ax.plot(steps / 1e6, values, label=name, linewidth=1.4)
    for ax, (_, title) in zip(axes, PANELS, strict=True):
        ax.set_xlabel("environment steps (millions)")
        ax.set_ylabel(f"{title} (rolling window, training.stats_window)")
        ax.set_title(title.capitalize())
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
    axes[0].axhline(threshold, color="grey", linestyle="--", linewidth=1,
                    label=f"{threshold:.0%} success")
    axes[0].legend(loc="lower right")  # success rises: the bottom right stays empty
    axes[1].legend(loc="upper right")
    out = Path(output)
    atomic_savefig(fig, out, format="png", dpi=120)
    plt.close(fig)
    return out
