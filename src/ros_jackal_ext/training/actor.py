"""A rollout actor: reads the run config and weights from the buffer directory, writes episodes.

An actor is stateless apart from its episode counter, which it recovers from the directory, so
it may start before the learner (it waits for config.yaml), be killed at any moment (a half
written episode is a ``.tmp-*`` file that nobody reads) and be restarted anywhere the directory
is mounted. One process runs an actor id at a time (``BUFFER/actor_<K>.lock``, training.locks), and
an actor whose parent died while no learner owns the directory exits (:func:`exit_when_orphaned`).
Everything random about episode ``seq`` of actor ``K`` (its world, the env's reset
seed, the exploration noise) is derived from (run seed, K, seq), so a restarted actor replays
the same schedule.
"""

from __future__ import annotations

import dataclasses
import functools
import logging
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
import torch

import ros_jackal_ext.envs.registration as registration
from ros_jackal_ext.envs.wrappers import StackFrame
from ros_jackal_ext.errors import BufferError
from ros_jackal_ext.rl_algos import nets, serialize
from ros_jackal_ext.rl_algos.actions import explore, scale_action
from ros_jackal_ext.training.buffer_dir import BufferDir, retry_when_disk_full
from ros_jackal_ext.training.config import RunConfig, run_config_from_dict
from ros_jackal_ext.training.episode_file import CollectedEpisode, write_episode
from ros_jackal_ext.training.locks import owner_alive, take_actor

__all__ = ["ActorReport", "episode_seed", "exit_when_orphaned", "make_env", "run_actor",
           "world_for_episode"]

log = logging.getLogger(__name__)
ORPHAN_CHECK_S = 0.25
"""How often an actor process checks whether it has been orphaned."""


def world_for_episode(worlds: tuple[str, ...], seed: int, actor_id: int, episode: int) -> str:
    """The world of episode ``episode`` of actor ``actor_id``.

    Episodes come in cycles of ``len(worlds)``; each cycle is a permutation seeded by (seed,
    cycle), and actor K reads it offset by K. Every actor therefore visits every world once per
    cycle, and at the same episode index different actors are in different worlds.
    """
    cycle, position = divmod(episode, len(worlds))
    order = np.random.default_rng([seed, cycle]).permutation(len(worlds))
    return worlds[int(order[(position + actor_id) % len(worlds)])]


def episode_seed(seed: int, actor_id: int, episode: int) -> int:
    """The env reset seed (and noise seed) of one episode, from (run seed, actor, episode)."""
    return int(np.random.SeedSequence([seed, actor_id, episode]).generate_state(1)[0])


def make_env(config: RunConfig) -> Any:
    """gymnasium.make with the run config's id and kwargs, stacked if td3.stack_frame > 1."""
    registration.register_envs()
    env = gymnasium.make(config.env.env_id, **config.env.kwargs)
    if config.td3.stack_frame > 1:
        env = StackFrame(env, config.td3.stack_frame)
    return env


@dataclass(frozen=True)
class ActorReport:
    """What one actor run did (for tests and the CLI's last line)."""

    episodes: int
    steps: int
    first_seq: int
    next_seq: int


def run_actor(root: str | Path, actor_id: int, *, max_episodes: int | None = None,
              should_stop: Callable[[], bool] = lambda: False) -> ActorReport:
    """Collect episodes into ``root/actor_<actor_id>/`` until the learner says stop.

    Args:
        root: the buffer directory.
        actor_id: this actor's id (unique among the run's actors).
        max_episodes: stop after this many episodes (None: until stop.json appears).
        should_stop: polled between steps and while waiting (signal handlers set it).

    Raises:
        BufferError: the run id changed under the actor (the directory was reused by a new run),
            or another process runs this actor id.
    """
    buffer = BufferDir(root)
    with take_actor(buffer.root, actor_id):  # before anything is read: one writer per id
        return _collect(buffer, actor_id, max_episodes, should_stop)


def _collect(buffer: BufferDir, actor_id: int, max_episodes: int | None,
             should_stop: Callable[[], bool]) -> ActorReport:
    """:func:`run_actor`'s loop, run while this process holds the actor's lock."""
    def finished() -> bool:  # told to stop, or the learner has finished the run
        return should_stop() or buffer.stop_requested()
    config, run_id = _wait_for_run(buffer, should_stop)
    torch.set_num_threads(config.actors.torch_threads)
    env = make_env(config)
    worlds = config.env.worlds or (str(config.env.kwargs["world_name"]),)
    low, high = env.action_space.low, env.action_space.high
    actor = nets.Actor(config.td3.sizes)
    policy = serialize.Policy(actor, low, high)
    buffer.prepare_actor_dir(actor_id)
    buffer.clean_temporaries(actor_id)
    seq = first_seq = buffer.next_seq(actor_id)
    version, noise, episodes, steps = -1, 0.0, 0, 0
    share: int | None = None  # lockstep: steps to collect with this version (None: no limit)
    round_version, round_steps = buffer.actor_round(actor_id)  # a restart resumes its share
    log.info("actor %d: run %s, starting at episode %d", actor_id, run_id, seq)
    try:
        while (max_episodes is None or episodes < max_episodes) and not buffer.stop_requested():
            if not _wait_for_slot(buffer, actor_id, config, should_stop):
                break
            _check_run_id(buffer, run_id)
            latest = buffer.latest_policy_version()
            if latest is not None and latest != version:  # reload at episode start only
                shipped = buffer.load_policy()
                if shipped is not None:
                    serialize.load_module(actor, shipped.tensors, where="policy")
                    version, noise = shipped.version, float(shipped.meta["exploration_noise"])
                    share = shipped.meta.get("round_steps")
                    if version != round_version:
                        round_version, round_steps = version, 0
            if version < 0 or (share is not None and round_steps >= share):
                time.sleep(config.actors.poll_interval_s)  # no weights yet, or share delivered
                continue
            seq = _free_seq(buffer, actor_id, seq)
            world = world_for_episode(worlds, config.env.seed, actor_id, seq)
            episode = _rollout(env, policy, world, noise, actor_id, seq, run_id, version,
                               episode_seed(config.env.seed, actor_id, seq), should_stop)
            if episode is None:
                break
            try:  # a full disk is waited out, unless the run ends meanwhile
                seq = _publish(buffer, episode, config, finished)
                round_steps += episode.length
                retry_when_disk_full(
                    functools.partial(buffer.save_actor_state, actor_id, seq, round_version,
                                      round_steps),
                    buffer.actor_dir(actor_id) / "state.json", config.actors.disk_full_timeout_s,
                    finished)
            except BufferError:
                if should_stop() or not buffer.stop_requested():
                    raise
                log.warning("actor %d: the learner finished while the disk was full; episode "
                            "%d (never to be read) is not written", actor_id, episode.seq)
                break
            episodes += 1
            steps += episode.length
    finally:
        env.close()
    return ActorReport(episodes=episodes, steps=steps, first_seq=first_seq, next_seq=seq)


def exit_when_orphaned(root: str | Path, actor_id: int, poll_s: float = ORPHAN_CHECK_S) -> None:
    """End this process once its parent has died and no learner owns ``root``.

    ``train`` kills its actors through the kernel (PR_SET_PDEATHSIG) when it dies; an actor
    started some other way (a script, ``srun``) would otherwise run on unseen. A thread checks
    every ``poll_s``, so it sees this within a second wherever the main thread is (a long env
    reset included). Both conditions are needed: an actor whose shell exited (``nohup``) still
    feeds a live learner, and one whose learner is restarting still has its parent.
    """
    parent = os.getppid()

    def watch() -> None:
        while os.getppid() == parent or owner_alive(root):
            time.sleep(poll_s)
        log.error("actor %d: parent process %d died and no learner owns %s; exiting (an "
                  "orphan; its unfinished episode is dropped)", actor_id, parent, root)
        os._exit(1)  # the main thread may be deep in a reset: no clean-up to wait for

    threading.Thread(target=watch, name=f"actor_{actor_id}-orphan-watch", daemon=True).start()


def _check_run_id(buffer: BufferDir, run_id: str) -> None:
    """Refuse to go on if the directory now belongs to another run.

    A corrupt run.json is only reported: the learner rewrites it when it starts.
    """
    try:
        current = buffer.run_id()
    except BufferError as err:
        log.warning("%s; carrying on with run %s", err, run_id)
        return
    if current != run_id:
        msg = f"expected run {run_id}, got {current}"
        raise BufferError(msg, where=buffer.run_path, field="run_id")


def _free_seq(buffer: BufferDir, actor_id: int, seq: int) -> int:
    """``seq``, or the next number whose file name nobody has taken.

    A stray file may sit there: an actor never overwrites, and must not crash on it either.
    """
    while os.path.lexists(buffer.episode_path(actor_id, seq)):
        log.warning("%s exists but this actor did not write it; skipping number %d",
                    buffer.episode_path(actor_id, seq), seq)
        seq += 1
    return seq


def _publish(buffer: BufferDir, episode: CollectedEpisode, config: RunConfig,
             should_stop: Callable[[], bool]) -> int:
    """Write the episode under the first free number from its own; returns the next number.

    A file that appeared under its name during the rollout moves the episode to the next free
    number (renumbered in its metadata too), so nothing is overwritten and nothing is lost. On a
    full disk the write is retried (``actors.disk_full_timeout_s``).
    """
    while True:
        path = buffer.episode_path(episode.actor_id, episode.seq)
        try:
            retry_when_disk_full(functools.partial(write_episode, path, episode), path,
                                 config.actors.disk_full_timeout_s, should_stop)
        except FileExistsError:
            seq = _free_seq(buffer, episode.actor_id, episode.seq)
            episode = dataclasses.replace(episode, seq=seq)
            continue
        return episode.seq + 1


def _wait_for_run(buffer: BufferDir, should_stop: Callable[[], bool]
                  ) -> tuple[RunConfig, str]:
    warned = False
    while True:
        try:
            found = buffer.read_run()
        except BufferError as err:  # corrupt run.json/config.yaml: the learner rewrites them
            if not warned:
                log.warning("%s; waiting for the learner to publish them again", err)
                warned = True
            found = None
        if found is not None:
            data, run_id = found
            return run_config_from_dict(data, where=buffer.config_path), run_id
        if should_stop():
            raise KeyboardInterrupt
        time.sleep(0.5)


def _wait_for_slot(buffer: BufferDir, actor_id: int, config: RunConfig,
                   should_stop: Callable[[], bool]) -> bool:
    """Back-pressure: wait while max_pending episodes are unread (False: told to stop)."""
    while len(buffer.pending(actor_id)) >= config.actors.max_pending:
        if should_stop() or buffer.stop_requested():
            return False
        time.sleep(config.actors.poll_interval_s)
    return not should_stop()


def _rollout(env: Any, policy: serialize.Policy, world: str, noise: float, actor_id: int, seq: int,
             run_id: str, version: int, seed: int, should_stop: Callable[[], bool]
             ) -> CollectedEpisode | None:
    """One episode with pi(s) + N(0, noise) in [-1, 1]; None if stopped midway."""
    rng = np.random.default_rng(seed)
    obs, _ = env.reset(seed=seed, options={"world": world})
    observations = [np.asarray(obs, dtype=np.float32)]
    actions, rewards = [], []
    terminated = truncated = False
    info: dict[str, Any] = {}
    while not (terminated or truncated):
        if should_stop():
            return None
        action = explore(policy.normalized(observations[-1]), noise, rng)
        obs, reward, terminated, truncated, info = env.step(
            scale_action(action, policy.action_low, policy.action_high))
        observations.append(np.asarray(obs, dtype=np.float32))
        actions.append(action)
        rewards.append(reward)
    sizes = policy.sizes
    summary = {"success": float(bool(info.get("success", False))),
               "collision": float(info.get("collision", 0) > 0),
               "time": float(info.get("time", 0.0)), "length": float(len(actions)),
               "return": float(np.sum(rewards)),
               "distance": float(info.get("distance_traveled", 0.0))}
    return CollectedEpisode(
        observations=np.stack(observations).reshape(-1, sizes.stack_frame, sizes.obs_dim),
        actions=np.stack(actions), rewards=np.asarray(rewards, dtype=np.float32),
        terminated=bool(terminated), truncated=bool(truncated), actor_id=actor_id, seq=seq,
        run_id=run_id, world=str(info.get("world", world)), policy_version=version, seed=seed,
        info=summary)
