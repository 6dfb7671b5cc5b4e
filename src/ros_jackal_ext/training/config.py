"""The run config: one YAML file describes a whole training run (env, TD3, schedule, actors).

Sections mirror upstream's ``env_config`` / ``training_config`` / ``container_config`` split, but
are validated frozen dataclasses: an unknown key or an out-of-range value is a ConfigError naming
the key (``configs/td3_extended.yaml: training.max_steps: expected an integer in [1, inf], ...``).
The network sizes, learning rates, n-step and buffer size live in ``td3`` (rl_algos.TD3Config),
so there is exactly one place for each number.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ros_jackal_ext.config import from_dict, load_yaml, spec, to_dict
from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.envs.registration import ENV_IDS
from ros_jackal_ext.errors import ConfigError, WorldError
from ros_jackal_ext.paths import resolve_world
from ros_jackal_ext.rl_algos.td3 import TD3Config
from ros_jackal_ext.sim.sdf import load_world

__all__ = ["ActorsSection", "EnvSection", "RunConfig", "TrainingSection", "check_env_kwargs",
           "check_memory", "check_run", "check_worlds", "load_run_config", "replay_bytes"]

DEFAULT_ENV_ID = "ros_jackal_ext/MotionControlContinuousLaser-v0"


@dataclass(frozen=True)
class EnvSection:
    """How every actor builds its env (upstream env_config)."""

    env_id: str = spec(DEFAULT_ENV_ID)
    """Gymnasium id passed to gymnasium.make."""
    kwargs: dict[str, Any] = spec(default_factory=dict)  # noqa: RUF009  (spec builds a field)
    """Keyword arguments of the env (task, max_step, rewards...); the env validates them."""
    worlds: tuple[str, ...] = spec(default_factory=tuple)
    """Worlds the actors cycle through (names in worlds/ or paths); empty: kwargs' world_name."""
    seed: int = spec(14, low=0)
    """Seed of world order and episode resets (with the actor id and episode number)."""


@dataclass(frozen=True)
class TrainingSection:
    """The learner's schedule (upstream training_args, with the intervals named in iterations)."""

    max_steps: int = spec(4_000_000, low=1)
    """Env steps (transitions) to train for."""
    pre_collect: int = spec(4096, low=0)
    """Env steps collected before the first update."""
    collect_per_step: int = spec(4096, low=1)
    """Env steps ingested per iteration, before its updates."""
    update_per_step: int = spec(1024, low=0)
    """TD3 updates per iteration (thesis: 1024 per 4096 steps, update-to-data 0.25)."""
    log_interval: int = spec(2, low=1)
    """Iterations between TensorBoard writes (upstream log_intervals)."""
    checkpoint_interval: int = spec(25, low=1)
    """Iterations between checkpoints (25 x 4096 steps = about 100k steps)."""
    keep_checkpoints: int = spec(2, low=1)
    """Checkpoints kept on disk (older ones are deleted)."""
    keep_policies: int = spec(3, low=1)
    """Actor weight versions kept in the buffer directory."""
    stats_window: int = spec(300, low=1)
    """Episodes in the rolling train/* statistics (upstream epinfo_buf)."""
    world_stats_window: int = spec(20, low=1)
    """Episodes per world in the rolling <world>/* statistics."""
    torch_threads: int = spec(2, low=1)
    """Intra-op threads of the learner's updates. Actors idle under back-pressure while the
    learner updates, so 2 threads do not fight them (bench_actors: 69 vs 41 updates/s)."""
    poll_interval_s: float = spec(0.05, low=0.0)
    """Seconds between scans of the buffer directory while waiting for episodes."""


@dataclass(frozen=True)
class ActorsSection:
    """The rollout actors (upstream container_config)."""

    num_actors: int = spec(6, low=1)
    """Actor processes that `train` starts."""
    max_pending: int = spec(20, low=1)
    """Episode files an actor may have waiting before it pauses (back-pressure; never drops)."""
    torch_threads: int = spec(1, low=1)
    """Intra-op threads of each actor's policy forward pass."""
    poll_interval_s: float = spec(0.1, low=0.0)
    """Seconds between checks while waiting for the config or for free pending slots."""
    disk_full_timeout_s: float = spec(600.0, low=0.0)
    """Seconds an actor keeps retrying (every 5 s, with a warning) to write on a full disk
    before it exits with a one-line error; its finished episode is kept in memory meanwhile."""
    lockstep: bool = spec(False)
    """Collect in rounds: each policy version tells every actor how many steps to collect with
    it (the round's steps / num_actors), and the learner waits for all num_actors actors and
    adds their episodes in (actor, seq) order. The same config then gives the same run, weights
    and curves, whatever the process timing, at the cost of actors idling while the learner
    updates. False: actors never wait for a version (upstream's asynchronous collection)."""


@dataclass(frozen=True)
class RunConfig:
    """A whole training run."""

    env: EnvSection = field(default_factory=EnvSection)
    td3: TD3Config = field(default_factory=TD3Config)
    training: TrainingSection = field(default_factory=TrainingSection)
    actors: ActorsSection = field(default_factory=ActorsSection)

    def to_dict(self) -> dict[str, Any]:
        """Plain mapping for YAML (config.yaml in the buffer and the TensorBoard table)."""
        data: dict[str, Any] = to_dict(self)
        return data

    def with_overrides(self, *, max_steps: int | None = None, num_actors: int | None = None,
                       seed: int | None = None, learner_threads: int | None = None) -> RunConfig:
        """A copy with the CLI's --max-steps, --actors, --seed and --learner-threads (None: keep).

        ``seed`` sets both ``env.seed`` (worlds, tasks, exploration) and ``td3.seed``
        (initialisation, replay sampling, target noise), so one number names a whole run.
        """
        data = self.to_dict()
        if max_steps is not None:
            data["training"]["max_steps"] = max_steps
        if num_actors is not None:
            data["actors"]["num_actors"] = num_actors
        if seed is not None:
            data["env"]["seed"] = data["td3"]["seed"] = seed
        if learner_threads is not None:
            data["training"]["torch_threads"] = learner_threads
        return run_config_from_dict(data, where="--max-steps/--actors/--seed/--learner-threads")

    @property
    def seed(self) -> int:
        """The run's seed as ``train --seed`` sets it (td3.seed; env.seed is set alongside)."""
        return self.td3.seed


def run_config_from_dict(data: dict[str, Any], *, where: str | Path) -> RunConfig:
    """Validate a mapping into a RunConfig, with the cross-field checks from_dict cannot do."""
    config = from_dict(RunConfig, data, where=where)
    if not isinstance(config.env.kwargs, dict):
        msg = f"expected a mapping, got {config.env.kwargs!r}"
        raise ConfigError(msg, where=where, field="env.kwargs")
    if not config.env.worlds and "world_name" not in config.env.kwargs:
        msg = "expected a non-empty list (or env.kwargs.world_name), got none"
        raise ConfigError(msg, where=where, field="env.worlds")
    if config.td3.buffer_size < 2 * config.training.collect_per_step:
        msg = (f"expected at least 2 x training.collect_per_step = "
               f"{2 * config.training.collect_per_step}, got {config.td3.buffer_size}")
        raise ConfigError(msg, where=where, field="td3.buffer_size")
    return config


def check_worlds(config: RunConfig, *, where: str | Path) -> None:
    """Resolve and parse every world of the run before any process starts.

    A missing or unreadable world would otherwise crash every actor at its first episode in
    that world, and a supervisor would restart them forever.

    Raises:
        ConfigError: naming the config, the key (``env.worlds[i]``) and the world's own error.
    """
    keyed = [(f"env.worlds[{i}]", w) for i, w in enumerate(config.env.worlds)] or \
        [("env.kwargs.world_name", str(config.env.kwargs["world_name"]))]
    for key, world in keyed:
        try:
            load_world(resolve_world(world))  # as the env's backends load it
        except WorldError as err:
            msg = f"expected a loadable world, got {err}"
            raise ConfigError(msg, where=where, field=key) from err


def replay_bytes(config: RunConfig) -> int:
    """Bytes the learner's replay buffer holds when full (rl_algos.ReplayBuffer's arrays)."""
    td3 = config.td3
    row = 4 * td3.stack_frame * td3.obs_dim + 4 * td3.action_dim + 4 + 4 + 1
    return int(td3.buffer_size) * row


def check_memory(config: RunConfig, *, where: str | Path, total: int | None = None) -> None:
    """Refuse a replay buffer that cannot fit in this machine's memory, before allocating it.

    The buffer's pages are mapped lazily, so a too-large one would fail hours later when it
    fills (or at once, with numpy's "cannot allocate 2.63 TiB").

    Raises:
        ConfigError: naming ``td3.buffer_size``, with the bytes needed and available.
    """
    if total is None:
        try:
            total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
        except (ValueError, OSError):  # not a POSIX system that reports it: nothing to check
            return
    need = replay_bytes(config)
    if need > total:
        msg = (f"expected a replay buffer that fits in this machine's memory ({total / 2**30:.1f} "
               f"GiB), got {config.td3.buffer_size} rows x {need // config.td3.buffer_size} "
               f"bytes = {need / 2**30:.1f} GiB")
        raise ConfigError(msg, where=where, field="td3.buffer_size")


def check_run(config: RunConfig, *, where: str | Path) -> None:
    """Everything a learner checks before any process starts: env keys, worlds and memory."""
    check_env_kwargs(config, where=where)
    check_worlds(config, where=where)
    check_memory(config, where=where)


ENV_OPTIONS = ("render_mode", "backend", "ros_options")
"""Keyword arguments of the project's env that are not EnvConfig keys."""


def check_env_kwargs(config: RunConfig, *, where: str | Path) -> None:
    """``env.kwargs`` of the project's own env ids against EnvConfig, naming the file and key.

    Without this a typo or an absurd value (``max_step: 1e11``) surfaced only inside each
    actor, after ``train`` had started its processes.
    """
    if config.env.env_id not in ENV_IDS:
        return
    kwargs = {k: v for k, v in config.env.kwargs.items() if k not in ENV_OPTIONS}
    from_dict(EnvConfig, kwargs, where=where, prefix="env.kwargs")


BASE_KEY = "base"
"""Top-level key naming the config a config varies (a path relative to the file)."""


def load_run_config(path: str | Path) -> RunConfig:
    """Read and validate a run config YAML (errors name the file and the key).

    A config may start from another: ``base: td3_barn.yaml`` takes every value of that file
    (itself possibly based on a third) and the rest of this file overrides it, mappings key by
    key and anything else (lists such as ``env.worlds`` included) whole. A variant then states
    only what it changes, so it cannot drift from its base.
    """
    return run_config_from_dict(_resolved_yaml(Path(path), ()), where=path)


def _resolved_yaml(path: Path, chain: tuple[Path, ...]) -> dict[str, Any]:
    """The mapping of ``path`` over its ``base`` chain (``chain``: the files that led here)."""
    data = load_yaml(path)
    if BASE_KEY not in data:
        return data
    base = data.pop(BASE_KEY)
    if not isinstance(base, str) or not base:
        msg = f"expected the file name of another run config, got {base!r}"
        raise ConfigError(msg, where=path, field=BASE_KEY)
    base_path = path.parent / base
    seen = (*chain, path.resolve())
    if base_path.resolve() in seen:
        msg = f"expected a chain of configs without a cycle, got {base!r} again"
        raise ConfigError(msg, where=path, field=BASE_KEY)
    if not base_path.exists():
        msg = f"expected an existing run config, got {base!r} (no {base_path})"
        raise ConfigError(msg, where=path, field=BASE_KEY)
    return _merged(_resolved_yaml(base_path, seen), data)


def _merged(base: dict[str, Any], override: dict[str, Any]) -> dict[str, Any]:
    """``base`` with ``override`` on top: mappings merge key by key, other values replace."""
    out = dict(base)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = _merged(out[key], value)
        else:
            out[key] = value
    return out
