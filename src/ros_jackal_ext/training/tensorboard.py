"""TensorBoard logging with ros_jackal's tags, so its users' dashboards keep working.

Tags (x axis: env steps), as upstream's train.py writes them:

* ``train/Episode_return``, ``train/Episode_length``, ``train/Success``, ``train/Collision``,
  ``train/Time`` (sim seconds): means over the last 300 episodes (upstream ``epinfo_buf``);
* ``train/fps`` (env steps per wall second), ``train/n_episode``, ``train/Steps``,
  ``train/Exploration_noise``, and TD3's ``train/Actor_loss``, ``train/Critic_loss`` (+ grad norms);
* ``<world file>/Success`` and the other episode tags per world, e.g. ``world_3.world/Success``,
  over the last 20 episodes of that world.

Plus ``train/Distance`` (metres driven) and ``train/Wall_time`` (seconds of training, the gaps
between resumed parts left out, so curves against wall time are honest), which upstream did not
have.
"""

from __future__ import annotations

import collections
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from torch.utils.tensorboard import SummaryWriter
from torch.utils.tensorboard.summary import hparams

from ros_jackal_ext.training.episode_file import INFO_KEYS

__all__ = ["EPISODE_TAGS", "EpisodeStats", "TrainLogger", "world_tag"]

EPISODE_TAGS: dict[str, str] = {
    "return": "Episode_return", "length": "Episode_length", "success": "Success",
    "collision": "Collision", "time": "Time", "distance": "Distance",
}
"""Info-summary key -> ros_jackal tag suffix."""


def world_tag(world: str) -> str:
    """Upstream's per-world tag prefix: the world file's name (``world_3`` -> ``world_3.world``)."""
    name = Path(world).name
    return name if name.endswith(".world") else f"{name}.world"


class EpisodeStats:
    """Rolling episode statistics: one window over all episodes and one per world."""

    def __init__(self, window: int = 300, world_window: int = 20):
        self.window = window
        self.world_window = world_window
        self.recent: collections.deque[tuple[str, dict[str, float]]] = collections.deque(
            maxlen=window)
        self.per_world: dict[str, collections.deque[dict[str, float]]] = {}
        self.episodes = 0

    def add(self, world: str, info: Mapping[str, float]) -> None:
        """Count one finished episode of ``world`` with its info summary."""
        record = {k: float(info[k]) for k in INFO_KEYS}
        self.recent.append((world, record))
        self.per_world.setdefault(world, collections.deque(maxlen=self.world_window)).append(
            record)
        self.episodes += 1

    def mean(self, key: str) -> float:
        """Mean of ``key`` over the main window (NaN before the first episode)."""
        if not self.recent:
            return float("nan")
        return sum(r[key] for _, r in self.recent) / len(self.recent)

    def scalars(self) -> dict[str, float]:
        """Every episode tag, ``train/*`` and per world."""
        out: dict[str, float] = {}
        if self.recent:
            out.update({f"train/{tag}": self.mean(key) for key, tag in EPISODE_TAGS.items()})
        for world, records in sorted(self.per_world.items()):
            for key, tag in EPISODE_TAGS.items():
                out[f"{world_tag(world)}/{tag}"] = sum(r[key] for r in records) / len(records)
        return out

    def state(self) -> dict[str, Any]:
        """JSON-able contents, for checkpoints (so a resumed run's curves continue smoothly)."""
        return {"episodes": self.episodes, "recent": [[w, r] for w, r in self.recent],
                "per_world": {w: list(rs) for w, rs in self.per_world.items()}}

    def load_state(self, state: Mapping[str, Any]) -> None:
        """Restore what :meth:`state` returned."""
        self.episodes = int(state["episodes"])
        self.recent.clear()
        self.recent.extend((str(w), dict(r)) for w, r in state["recent"])
        self.per_world = {w: collections.deque((dict(r) for r in rs), maxlen=self.world_window)
                          for w, rs in state["per_world"].items()}


def _flatten(data: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    flat: dict[str, Any] = {}
    for key, value in data.items():
        name = f"{prefix}.{key}" if prefix else str(key)
        if isinstance(value, Mapping):
            flat.update(_flatten(value, name))
        elif isinstance(value, bool | int | float | str):
            flat[name] = value
        else:
            flat[name] = str(value)
    return flat


class TrainLogger:
    """A SummaryWriter on the run's logdir; on resume, events past the checkpoint are purged."""

    def __init__(self, logdir: str | Path, *, purge_step: int | None = None):
        self.writer = SummaryWriter(log_dir=str(logdir), purge_step=purge_step)

    def log_config(self, config: Mapping[str, Any]) -> None:
        """The run config as a text table and as TensorBoard hparams (written once at start)."""
        flat = _flatten(config)
        rows = ["| key | value |", "|---|---|"] + [f"| {k} | {v} |" for k, v in flat.items()]
        self.writer.add_text("config", "\n".join(rows), global_step=0)
        experiment, start, end = hparams(flat, {"train/Success": 0.0, "train/Collision": 0.0})
        file_writer = self.writer._get_file_writer()
        for summary in (experiment, start, end):
            file_writer.add_summary(summary)

    def log(self, step: int, scalars: Mapping[str, float]) -> None:
        """Write scalars at env step ``step`` and flush (TensorBoard sees them at once)."""
        for tag, value in scalars.items():
            self.writer.add_scalar(tag, value, global_step=step)
        self.writer.flush()

    def close(self) -> None:
        """Flush and close the event file."""
        self.writer.close()
