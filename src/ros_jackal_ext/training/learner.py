"""The learner: ingests the actors' episodes, runs TD3 updates, ships weights, logs, checkpoints.

Schedule (upstream train.py, thesis values in configs/td3_extended.yaml): publish the config and
weights version 1; then repeat

1. ingest until ``collect_per_step`` new env steps have arrived (``pre_collect`` more in the
   first round, which upstream collects before its first update),
2. run ``update_per_step`` TD3 updates per ``collect_per_step`` steps ingested (update-to-data
   1024 / 4096 = 0.25, exact although a round ends on whole episodes),
3. publish the new weights (actors pick them up at their next episode start),
4. every ``log_interval`` iterations write TensorBoard, every ``checkpoint_interval`` checkpoint,

until ``max_steps`` env steps, then checkpoint and write stop.json. SIGINT/SIGTERM end the run
early with a checkpoint, so ``--resume`` loses nothing. ``LOGDIR/progress.json`` holds the
counters for the ``train`` supervisor's progress bar.

With ``actors.lockstep`` a round is exact: each weights file carries ``round_steps``, every
actor's share of the round, and step 1 waits for all ``num_actors`` shares and adds them in
(actor, seq) order, so the run no longer depends on process timing.
"""

from __future__ import annotations

import json
import logging
import math
import time
import uuid
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ros_jackal_ext.atomic import atomic_write_text
from ros_jackal_ext.config import to_dict
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.rl_algos.replay import ReplayBuffer
from ros_jackal_ext.rl_algos.serialize import save_policy
from ros_jackal_ext.rl_algos.td3 import TD3
from ros_jackal_ext.training import checkpoints as ckpt
from ros_jackal_ext.training.actor import make_env
from ros_jackal_ext.training.buffer_dir import BufferDir, PublishedActor
from ros_jackal_ext.training.config import RunConfig
from ros_jackal_ext.training.episode_file import CollectedEpisode, EpisodeSpec
from ros_jackal_ext.training.ingest import Ingestor
from ros_jackal_ext.training.tensorboard import EpisodeStats, TrainLogger

__all__ = ["Learner", "progress_path"]

log = logging.getLogger(__name__)
LOSS_EVERY = 32
"""Compute the logged losses on every 32nd update only (grad norms and .item() cost time)."""
WAITING_LOG_S = 30.0
"""Seconds between the lockstep learner's "waiting for actors" log lines."""
SUCCESS_THRESHOLDS = (0.5, 0.8, 0.9, 0.95)
"""Success levels whose first crossing progress.json records (a full stats window only)."""


def policy_path(logdir: str | Path) -> Path:
    """Where the learner keeps the deployable actor of a run."""
    return Path(logdir) / "policy.safetensors"


def progress_path(logdir: str | Path) -> Path:
    """The learner's progress file (counters for the supervisor's progress bar)."""
    return Path(logdir) / "progress.json"


class Learner:
    """One training run's learner process (see the module docstring for the schedule)."""

    def __init__(self, config: RunConfig, buffer: str | Path, logdir: str | Path, *,
                 resume: bool = False, init_from: str | Path | None = None,
                 should_stop: Callable[[], bool] = lambda: False):
        if resume and init_from is not None:
            msg = "expected --resume or --init-from, not both"
            raise ConfigError(msg, where="learner", field="--init-from")
        self.config = config
        self.buffer = BufferDir(buffer)
        self.logdir = Path(logdir)
        self.should_stop = should_stop
        torch.set_num_threads(config.training.torch_threads)
        low, high, self.time_step = _check_env(config)
        self.action_bounds = (low, high)
        td3_cfg = config.td3
        saved = ckpt.saved_precision(self.logdir) if resume and td3_cfg.bf16 == "auto" else None
        self.td3 = TD3(td3_cfg, saved.resumed("auto") if saved else None)
        log.info(self.td3.precision.line())
        self.replay = ReplayBuffer(td3_cfg.buffer_size, (td3_cfg.stack_frame, td3_cfg.obs_dim),
                                   td3_cfg.action_dim, gamma=td3_cfg.gamma, n_step=td3_cfg.n_step)
        self.stats = EpisodeStats(config.training.stats_window, config.training.world_stats_window)
        self.rng = np.random.default_rng([td3_cfg.seed, 1])  # replay sampling
        self.env_steps = self.iteration = self.policy_version = 0
        self.wall_s = 0.0
        self._started = time.monotonic()
        self._process_start = time.time()
        self.resumed_from: dict[str, Any] | None = None
        """The checkpoint a --resume continued (path, env steps), for the supervisor's screen."""
        self.thresholds: dict[str, dict[str, float] | None] = {
            str(level): None for level in SUCCESS_THRESHOLDS}
        ledger: dict[int, int] = {}
        existing = ckpt.run_id_for_resume(self.buffer, self.logdir) if resume else \
            self.buffer.run_id()
        if resume:
            if existing is None:
                msg = ("expected a buffer directory of an earlier run (run.json), "
                       "got none")
                raise ConfigError(msg, where=self.buffer.root, field="--resume")
            self.run_id = existing
            ledger = self._restore()
        else:
            if existing is not None:
                msg = (f"expected an empty buffer directory, got run {existing}; "
                       "pass --resume to continue it or choose another --buffer")
                raise ConfigError(msg, where=self.buffer.root, field="--buffer")
            self.run_id = uuid.uuid4().hex[:12]
            if init_from is not None:
                log.info("init-from: %s", ckpt.load_init_weights(init_from, self.td3))
        self.ingestor = Ingestor(self.buffer, EpisodeSpec(self.run_id, td3_cfg.stack_frame,
                                                          td3_cfg.obs_dim, td3_cfg.action_dim,
                                                          max_steps=td3_cfg.buffer_size - 1),
                                 ledger)
        self.logger: TrainLogger | None = None
        self._progress_written = 0.0
        self._checkpointed_at = -1

    def _restore(self) -> dict[int, int]:
        path = ckpt.latest_checkpoint(self.logdir)
        if path is None:  # crashed before the first checkpoint: replay every episode file
            log.warning("no checkpoint in %s: re-ingesting every episode of run %s",
                        self.logdir, self.run_id)
            self.policy_version = (self.buffer.latest_policy_version() or 0)
            return {}
        restored = ckpt.load_checkpoint(path, self.td3)
        state = restored.state
        if state["run_id"] != self.run_id:
            msg = f"expected run {self.run_id} (run.json), got {state['run_id']}"
            raise ConfigError(msg, where=path, field="run_id")
        self.replay = restored.replay
        self.env_steps, self.iteration = int(state["env_steps"]), int(state["iteration"])
        # versions published after the checkpoint exist: never reuse their numbers, or an actor
        # holding one would not reload (and a lockstep actor would count its old share)
        self.policy_version = max(int(state["policy_version"]),
                                  self.buffer.latest_policy_version() or 0)
        self.wall_s = float(state["wall_s"])
        self.thresholds.update(state.get("thresholds", {}))
        self.stats.load_state(state["stats"])
        self.rng = ckpt.restore_numpy_rng(state["rng"])
        log.info("resumed from %s at %d env steps", path, self.env_steps)
        self.resumed_from = {"checkpoint": str(path), "env_steps": self.env_steps}
        return {int(k): int(v) for k, v in state["ledger"].items()}

    # ------------------------------------------------------------------------------ main loop
    def run(self) -> bool:
        """Train until max_steps (True) or until told to stop (False); checkpoints either way."""
        cfg = self.config.training
        self.buffer.write_run(self.config.to_dict(), self.run_id)
        self.buffer.clear_stop()
        self.ingestor.recover()
        self.logger = TrainLogger(self.logdir, purge_step=self.env_steps or None)
        if self.env_steps == 0:
            self.logger.log_config(self.config.to_dict())
        self._publish()
        started = self._started = time.monotonic() - self.wall_s  # wall_s adds up resumed parts
        finished = False
        try:
            while self.env_steps < cfg.max_steps:
                window_start, window_steps = time.monotonic(), self.env_steps
                collect = self._collect_round if self.config.actors.lockstep else self._collect
                if not collect(self._round_steps()):
                    return False
                self._write_progress(phase="updating", force=True)
                losses = self._update(self._round_updates(self.env_steps - window_steps))
                self.iteration += 1
                self._publish()
                self.wall_s = time.monotonic() - started
                if self.iteration % cfg.log_interval == 0:
                    fps = (self.env_steps - window_steps) / max(time.monotonic() - window_start,
                                                                1e-9)
                    self._log(losses, fps)
                    self._save_policy()
                if self.iteration % cfg.checkpoint_interval == 0:
                    self._checkpoint()
            finished = True
            return True
        finally:
            self.wall_s = time.monotonic() - started
            if self._checkpointed_at != self.env_steps:
                self._checkpoint()
            self._save_policy()
            if finished:
                self.buffer.request_stop(f"reached {self.env_steps} env steps",
                                         self.policy_version)
            self._write_progress(force=True, phase="finished" if finished else "stopped")
            self.logger.close()

    def _round_steps(self) -> int:
        """Env steps the coming round ingests (never past max_steps)."""
        cfg = self.config.training
        target = cfg.collect_per_step + (cfg.pre_collect if self.iteration == 0 else 0)
        return max(0, min(target, cfg.max_steps - self.env_steps))

    def _round_updates(self, collected: int) -> int:
        """``update_per_step`` per ``collect_per_step`` steps the round ingested, pre_collect aside.

        A round ends on whole episodes, so it ingests a little more than it asked for (with
        lockstep up to one episode per actor); scaling the updates keeps update-to-data exact.
        """
        cfg = self.config.training
        fresh = collected - (cfg.pre_collect if self.iteration == 0 else 0)
        return max(0, round(cfg.update_per_step * fresh / cfg.collect_per_step))

    def _share(self, target: int) -> int:
        """Lockstep: each actor's env steps of a round of ``target`` steps."""
        return math.ceil(target / self.config.actors.num_actors)

    def _collect(self, target: int) -> bool:
        """Ingest ``target`` new env steps; False if told to stop first."""
        collected = 0
        while collected < target:
            if self.should_stop():
                return False
            episodes = self.ingestor.poll(max_steps=target - collected)
            for episode in episodes:
                self._add(episode)
                collected += episode.length
            self._write_progress(phase="collecting")
            if not episodes:
                time.sleep(self.config.training.poll_interval_s)
        return True

    def _collect_round(self, target: int) -> bool:
        """Lockstep: ingest every actor's share of the round, then add it in (actor, seq) order.

        A share counts only episodes made with the current weights, by actors 0 .. num_actors-1;
        episodes of older weights (written before a --resume) are added but not counted.
        Returns False if told to stop first.
        """
        share = self._share(target)
        delivered = dict.fromkeys(range(self.config.actors.num_actors), 0)
        held: list[CollectedEpisode] = []
        last_log = time.monotonic()
        try:
            while missing := [a for a, steps in delivered.items() if steps < share]:
                if self.should_stop():
                    return False
                episodes = self.ingestor.poll()
                for episode in episodes:
                    held.append(episode)
                    if episode.policy_version == self.policy_version and \
                            episode.actor_id in delivered:
                        delivered[episode.actor_id] += episode.length
                self._write_progress(phase=f"round: {len(missing)} actors to go")
                if not episodes:
                    if time.monotonic() - last_log > WAITING_LOG_S:
                        log.info("lockstep: waiting for actors %s (%d steps each with weights "
                                 "version %d)", missing, share, self.policy_version)
                        last_log = time.monotonic()
                    time.sleep(self.config.training.poll_interval_s)
            return True
        finally:  # consumed episodes always reach the replay buffer (the ledger counts them)
            for episode in sorted(held, key=lambda e: (e.actor_id, e.seq)):
                self._add(episode)

    def _add(self, episode: CollectedEpisode) -> None:
        self.replay.add_episode(episode.observations, episode.actions, episode.rewards,
                                episode.terminated, episode.truncated)
        self.env_steps += episode.length
        self.stats.add(episode.world, episode.info)
        self._record_thresholds()

    def _record_thresholds(self) -> None:
        """Note the env steps and wall time at which the success window first reaches a level.

        Only a full window counts (``training.stats_window`` episodes), so a lucky first handful
        of episodes cannot claim a level; wall time leaves out the gaps between resumed parts.
        """
        if self.stats.episodes < self.config.training.stats_window:
            return
        success = self.stats.mean("success")
        for level in SUCCESS_THRESHOLDS:
            key = str(level)
            if self.thresholds[key] is None and success >= level:
                self.thresholds[key] = {"env_steps": self.env_steps,
                                        "wall_s": round(time.monotonic() - self._started, 1)}
                log.info("success window reached %.0f %% at %d env steps, %.1f min", level * 100,
                         self.env_steps, (time.monotonic() - self._started) / 60)

    def _update(self, updates: int) -> dict[str, float]:
        """``updates`` TD3 updates; returns the mean of the sampled loss scalars."""
        totals: dict[str, list[float]] = {}
        batch_size = self.config.td3.batch_size
        for i in range(updates):
            if self.should_stop():
                break
            info = self.td3.update(self.replay.sample(batch_size, self.rng),
                                   log=(i % LOSS_EVERY == LOSS_EVERY - 1 or i == updates - 1))
            for key, value in info.items():
                totals.setdefault(key, []).append(value)
        return {key: float(np.mean(values)) for key, values in totals.items()}

    def _exploration_noise(self) -> float:
        return self.config.td3.exploration_noise(self.env_steps / self.config.training.max_steps)

    def _publish(self) -> None:
        self.policy_version += 1
        lockstep = self.config.actors.lockstep
        meta = {"exploration_noise": self._exploration_noise(), "env_steps": self.env_steps,
                "sizes": to_dict(self.config.td3.sizes), "run_id": self.run_id,
                "round_steps": self._share(self._round_steps()) if lockstep else None}
        published = PublishedActor(self.policy_version, self.td3.actor_tensors(), meta)
        self.buffer.publish_policy(published, keep=self.config.training.keep_policies)

    def _save_policy(self) -> None:
        """Write the current actor to ``LOGDIR/policy.safetensors`` (evaluate, the policy node).

        It is upstream's ``last_policy``, but loadable without pickle.
        """
        save_policy(policy_path(self.logdir), self.td3.actor, *self.action_bounds,
                    self.time_step)

    def _log(self, losses: dict[str, float], fps: float) -> None:
        assert self.logger is not None
        scalars = {**self.stats.scalars(), **{f"train/{k}": v for k, v in losses.items()}}
        scalars.update({"train/fps": fps, "train/n_episode": float(self.stats.episodes),
                        "train/Steps": float(self.env_steps),
                        "train/Wall_time": time.monotonic() - self._started,
                        "train/Exploration_noise": self._exploration_noise(),
                        "train/Quarantined": float(self.ingestor.quarantined)})
        self.logger.log(self.env_steps, scalars)

    def _checkpoint(self) -> None:
        state = {"run_id": self.run_id, "env_steps": self.env_steps, "iteration": self.iteration,
                 "episodes": self.stats.episodes, "policy_version": self.policy_version,
                 "updates": self.td3.num_updates, "wall_s": self.wall_s,
                 "thresholds": self.thresholds,
                 "ledger": {str(k): v for k, v in self.ingestor.ledger.items()},
                 "stats": self.stats.state(), "rng": ckpt.numpy_rng_state(self.rng)}
        ckpt.save_checkpoint(self.logdir, self.td3, self.replay, state,
                             keep=self.config.training.keep_checkpoints)
        self._checkpointed_at = self.env_steps
        self.ingestor.commit()

    def _write_progress(self, *, phase: str, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self._progress_written < 1.0:
            return
        self._progress_written = now
        progress = {"phase": phase, "env_steps": self.env_steps,
                    "max_steps": self.config.training.max_steps, "episodes": self.stats.episodes,
                    "updates": self.td3.num_updates, "iteration": self.iteration,
                    "success": self.stats.mean("success"),
                    "collision": self.stats.mean("collision"),
                    "quarantined": self.ingestor.quarantined, "time": time.time(),
                    "wall_s": round(time.monotonic() - self._started, 1),
                    "thresholds": self.thresholds,
                    "precision": self.td3.precision.to_dict(),
                    "started": self._process_start, "resumed_from": self.resumed_from}
        atomic_write_text(progress_path(self.logdir), json.dumps(progress) + "\n")


def _check_env(config: RunConfig) -> tuple[list[float], list[float], float]:
    """Build the env once so a bad env config fails here, not in every actor.

    Returns the env's action bounds (low, high) and seconds per action, which the deployable
    policy file records.
    """
    env = make_env(config)
    try:
        shape: Any = env.observation_space.shape
        expected = (config.td3.obs_dim,) if config.td3.stack_frame == 1 else (
            config.td3.stack_frame, config.td3.obs_dim)
        if tuple(shape) != expected and int(np.prod(shape)) != int(np.prod(expected)):
            msg = (f"expected observations of shape {list(expected)} (td3.obs_dim, "
                   f"td3.stack_frame), got {list(shape)}")
            raise ConfigError(msg, where=config.env.env_id, field="observation_space")
        if env.action_space.shape != (config.td3.action_dim,):
            msg = (f"expected {config.td3.action_dim} action components, got "
                   f"{env.action_space.shape}")
            raise ConfigError(msg, where=config.env.env_id, field="td3.action_dim")
        time_step = float(env.unwrapped.config.time_step)
        return env.action_space.low.tolist(), env.action_space.high.tolist(), time_step
    finally:
        env.close()
