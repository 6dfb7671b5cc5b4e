"""actors.lockstep: rounds of exact size, so the same config gives the same run bit for bit."""

from __future__ import annotations

import json
import os
import select
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
import safetensors.numpy
import yaml
from conftest import cli, run_config_dict, wait_for

from ros_jackal_ext.rl_algos.nets import Actor
from ros_jackal_ext.training import checkpoints as ckpt
from ros_jackal_ext.training.buffer_dir import BufferDir, PublishedActor
from ros_jackal_ext.training.curves import load_scalars
from ros_jackal_ext.training.episode_file import EpisodeSpec
from ros_jackal_ext.training.ingest import Ingestor
from ros_jackal_ext.training.learner import policy_path, progress_path

RUN = "run_lockstep"
CURVES = ("train/Success", "train/Episode_return", "train/Critic_loss")


def _train(tmp_path: Path, name: str, world: Path, seed: int) -> tuple[dict, dict, dict]:
    data = run_config_dict(world, td3={"hidden": 32, "seed": seed},
                           training={"max_steps": 1500, "pre_collect": 200,
                                     "collect_per_step": 300, "update_per_step": 30},
                           actors={"lockstep": True, "max_pending": 2})
    config = tmp_path / f"{name}.yaml"
    config.write_text(yaml.safe_dump(data))
    logdir = tmp_path / name / "logs"
    train = cli("train", "--config", str(config), "--actors", "2",
                "--buffer", str(tmp_path / name / "buffer"), "--logdir", str(logdir))
    out, _ = train.communicate(timeout=300)
    assert train.returncode == 0, out.decode()[-3000:]
    progress = json.loads(progress_path(logdir).read_text())
    return (safetensors.numpy.load_file(policy_path(logdir)), load_scalars(logdir, CURVES),
            progress)


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_lockstep_runs_with_one_seed_are_identical(tmp_path: Path, arena_world: Path) -> None:
    weights, curves, progress = _train(tmp_path, "first", arena_world, seed=3)
    again_weights, again_curves, again_progress = _train(tmp_path, "again", arena_world, seed=3)
    other_weights, _, _ = _train(tmp_path, "other", arena_world, seed=4)
    assert progress["env_steps"] == again_progress["env_steps"] >= 1500
    # rounds end on whole episodes, one per actor, so they overshoot their 300 steps; the
    # updates scale with what arrived: 30 per 300 steps after the 200 of pre-collect
    exact = 30 * (progress["env_steps"] - 200) / 300
    assert abs(progress["updates"] - exact) <= 0.5 * progress["iteration"]
    assert progress["env_steps"] > 200 + 300 * progress["iteration"]  # the overshoot is real
    assert weights.keys() == again_weights.keys()
    for name, tensor in weights.items():
        np.testing.assert_array_equal(tensor, again_weights[name], err_msg=name)
    for tag in CURVES:
        steps, values = curves[tag]
        assert len(steps) >= 4, tag  # a round is logged every iteration
        np.testing.assert_array_equal(steps, again_curves[tag][0], err_msg=tag)
        np.testing.assert_array_equal(values, again_curves[tag][1], err_msg=tag)
    # the comparison can see a difference: another learner seed gives other weights
    assert any(not np.array_equal(t, other_weights[n]) for n, t in weights.items())


def _publish(buffer: BufferDir, config: dict, version: int, round_steps: int) -> None:
    from ros_jackal_ext.training.config import run_config_from_dict

    run = run_config_from_dict(config, where="test")
    if version == 1:
        buffer.write_run(run.to_dict(), RUN)
    weights = Actor(run.td3.sizes).state_dict()
    buffer.publish_policy(PublishedActor(version, weights, {"exploration_noise": 0.3,
                                                    "round_steps": round_steps}))


def _wait_for_line(proc: subprocess.Popen[bytes], text: str, timeout_s: float) -> None:
    """Read the child's output until a line contains ``text`` (without blocking past timeout)."""
    assert proc.stdout is not None
    seen, deadline = b"", time.monotonic() + timeout_s
    while text.encode() not in seen:
        ready, _, _ = select.select([proc.stdout], [], [], max(0.0, deadline - time.monotonic()))
        if not ready or proc.poll() is not None:
            pytest.fail(f"expected {text!r} from the actor, got {seen.decode()!r}")
        seen += os.read(proc.stdout.fileno(), 4096)


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_an_actor_collects_its_share_then_waits_even_across_kill_9(
        tmp_path: Path, arena_world: Path) -> None:
    config = run_config_dict(arena_world, actors={"lockstep": True, "max_pending": 100})
    buffer = BufferDir(tmp_path)
    _publish(buffer, config, version=1, round_steps=120)
    first = cli("actor", "--buffer", str(tmp_path), "--id", "0")
    try:
        wait_for(lambda: buffer.actor_round(0)[1] >= 120, 120, "the actor's share of 120 steps")
        written = len(buffer.pending(0))
        time.sleep(1.0)  # an actor that ignored its share would write thousands of steps by now
        assert len(buffer.pending(0)) == written
        assert first.poll() is None  # waiting for the next version, not finished
    finally:
        first.send_signal(signal.SIGKILL)
        first.wait()
    version, steps = buffer.actor_round(0)
    assert version == 1
    assert 120 <= steps < 120 + 50  # 50: max_step, the longest episode
    second = cli("actor", "--buffer", str(tmp_path), "--id", "0", "--max-episodes", "1")
    try:
        _wait_for_line(second, "starting at episode", 60)
        time.sleep(1.0)  # the restarted actor knows its share of version 1 is done
        assert len(buffer.pending(0)) == written
        _publish(buffer, config, version=2, round_steps=10)
        out, _ = second.communicate(timeout=120)
    finally:
        second.kill()
    assert second.returncode == 0, out.decode()
    episodes = Ingestor(buffer, EpisodeSpec(RUN, 1, 724)).poll()
    assert [e.seq for e in episodes] == list(range(written + 1))
    assert {e.policy_version for e in episodes[:-1]} == {1}
    assert episodes[-1].policy_version == 2


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_a_lockstep_run_resumes_after_kill_9_of_learner_and_actors(tmp_path: Path,
                                                              arena_world: Path) -> None:
    data = run_config_dict(arena_world, training={
        "max_steps": 2500, "pre_collect": 200, "collect_per_step": 300, "update_per_step": 30,
        "checkpoint_interval": 2}, actors={"lockstep": True, "max_pending": 2})
    config = tmp_path / "run.yaml"
    config.write_text(yaml.safe_dump(data))
    buffer_dir, logdir = tmp_path / "buffer", tmp_path / "logs"
    buffer = BufferDir(buffer_dir)
    args = ("--config", str(config), "--actors", "2", "--buffer", str(buffer_dir),
            "--logdir", str(logdir))
    first = [cli("learner", *args)] + [cli("actor", "--buffer", str(buffer_dir), "--id", str(k))
                                       for k in (0, 1)]

    def checkpoint_state() -> dict:
        latest = ckpt.latest_checkpoint(logdir)
        if latest is None:
            return {"policy_version": 1 << 30}
        return json.loads((latest / "state.json").read_text())["learner"]

    try:  # weights newer than the checkpoint are out: a resumed learner must not reuse them
        wait_for(lambda: (buffer.latest_policy_version() or 0) > checkpoint_state()[
            "policy_version"], 120, "weights published after a checkpoint")
    finally:
        for proc in first:  # the learner and both actors, with no chance to checkpoint
            proc.send_signal(signal.SIGKILL)
            proc.wait()
    published, saved = buffer.latest_policy_version(), checkpoint_state()
    assert published is not None
    assert published > saved["policy_version"]
    second = cli("train", *args, "--resume")
    out, _ = second.communicate(timeout=300)
    assert second.returncode == 0, out.decode()[-3000:]
    progress = json.loads(progress_path(logdir).read_text())
    assert progress["phase"] == "finished"
    assert progress["env_steps"] >= 2500
    assert progress["episodes"] == sum(seq + 1 for seq in buffer.read_ledger().values())
    # numbering carried on after the killed run's newest weights: one at the restart, then one
    # per iteration after the checkpoint's
    assert buffer.latest_policy_version() == published + 1 + progress["iteration"] - \
        saved["iteration"]
