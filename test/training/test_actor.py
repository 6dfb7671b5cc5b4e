from __future__ import annotations

import signal
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from conftest import cli, make_config, wait_for

from ros_jackal_ext.rl_algos.nets import Actor
from ros_jackal_ext.training.actor import episode_seed, run_actor, world_for_episode
from ros_jackal_ext.training.buffer_dir import BufferDir, PublishedActor
from ros_jackal_ext.training.episode_file import EpisodeSpec
from ros_jackal_ext.training.ingest import Ingestor

RUN = "run_actor"
WORLDS = tuple(f"world_{i}.world" for i in range(16))


def test_worlds_are_covered_evenly_and_deterministically() -> None:
    for actor in range(6):
        for cycle in range(3):
            drawn = [world_for_episode(WORLDS, 14, actor, e) for e in range(16 * cycle,
                                                                              16 * cycle + 16)]
            assert sorted(drawn) == sorted(WORLDS)  # each world once per cycle of 16
    for episode in range(40):  # at one episode index the six actors are in six worlds
        assert len({world_for_episode(WORLDS, 14, a, episode) for a in range(6)}) == 6
    assert world_for_episode(WORLDS, 14, 2, 33) == world_for_episode(WORLDS, 14, 2, 33)
    assert Counter(world_for_episode(WORLDS, 1, 0, e) for e in range(160)) == Counter(
        dict.fromkeys(WORLDS, 10))
    assert episode_seed(14, 0, 5) != episode_seed(14, 1, 5) != episode_seed(14, 0, 6)


def _publish(buffer: BufferDir, config) -> None:
    buffer.write_run(config.to_dict(), RUN)
    weights = Actor(config.td3.sizes).state_dict()
    buffer.publish_policy(PublishedActor(1, weights, {"exploration_noise": 0.3}))


def test_actor_writes_valid_episodes_in_the_scheduled_worlds(tmp_path: Path,
                                                             arena_world: Path) -> None:
    config = make_config(arena_world)
    buffer = BufferDir(tmp_path)
    _publish(buffer, config)
    report = run_actor(tmp_path, 2, max_episodes=3)
    assert (report.episodes, report.first_seq, report.next_seq) == (3, 0, 3)
    episodes = Ingestor(buffer, EpisodeSpec(RUN, 1, 724)).poll()
    assert [e.seq for e in episodes] == [0, 1, 2]
    assert sum(e.length for e in episodes) == report.steps
    for episode in episodes:
        assert episode.policy_version == 1
        assert episode.world == "open_arena.world"
        assert episode.terminated or episode.truncated
        assert episode.info["length"] == episode.length
        assert abs(episode.info["return"] - float(episode.rewards.sum())) < 1e-3
        assert (episode.actions != 0).any()


def test_back_pressure_waits_instead_of_dropping(tmp_path: Path, arena_world: Path) -> None:
    config = make_config(arena_world, actors={"max_pending": 3})
    buffer = BufferDir(tmp_path)
    _publish(buffer, config)
    actor = cli("actor", "--buffer", str(tmp_path), "--id", "0", "--max-episodes", "6")
    try:
        wait_for(lambda: len(buffer.pending(0)) == 3, 60, "3 pending episodes")
        assert actor.poll() is None  # waiting, not exiting and not overwriting
        ingestor = Ingestor(buffer, EpisodeSpec(RUN, 1, 724))
        got = [e.seq for e in ingestor.poll()]
        wait_for(lambda: actor.poll() is not None, 60, "the actor to finish")
        got += [e.seq for e in ingestor.poll()]
    finally:
        actor.kill()
        actor.wait()
    assert actor.returncode == 0
    assert got == list(range(6))


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_actor_waits_for_the_learner_then_survives_kill_9(tmp_path: Path,
                                                          arena_world: Path) -> None:
    # A full folder (max_pending) stops the first actor at a known episode count however fast
    # it runs; the test then plays the learner and reads them, so the restart has room to write.
    config = make_config(arena_world, actors={"max_pending": 5})
    buffer = BufferDir(tmp_path)
    first = cli("actor", "--buffer", str(tmp_path), "--id", "1")  # before any config exists
    try:
        wait_for(lambda: first.poll() is None, 1, "the actor to be running")
        _publish(buffer, config)
        wait_for(lambda: len(buffer.pending(1)) == 5, 120, "a full folder of 5 episodes")
    finally:
        first.send_signal(signal.SIGKILL)
        first.wait()
    ingestor = Ingestor(buffer, EpisodeSpec(RUN, 1, 724))
    seqs = [e.seq for e in ingestor.poll()]
    assert seqs == list(range(5))
    second = cli("actor", "--buffer", str(tmp_path), "--id", "1", "--max-episodes", "2")
    out, _ = second.communicate(timeout=120)
    assert second.returncode == 0, out.decode()
    seqs += [e.seq for e in ingestor.poll()]
    assert seqs == list(range(7))  # the restart carries on at 5: no gap, no reuse
    assert all(p.name == "state.json" or p.is_dir() for p in buffer.actor_dir(1).iterdir())


def test_stacked_frames_reach_the_episode_file(tmp_path: Path, arena_world: Path) -> None:
    config = make_config(arena_world, td3={"stack_frame": 4})
    buffer = BufferDir(tmp_path)
    _publish(buffer, config)
    run_actor(tmp_path, 0, max_episodes=1)
    (episode,) = Ingestor(buffer, EpisodeSpec(RUN, 4, 724)).poll()
    obs = episode.observations  # [T + 1, 4, 724], oldest frame first
    assert obs.shape[1:] == (4, 724)
    np.testing.assert_array_equal(obs[0, 0], obs[0, 3])  # reset fills every slot
    np.testing.assert_array_equal(obs[1, 2], obs[0, 3])  # and the window slides by one
