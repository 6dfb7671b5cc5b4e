from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from conftest import synthetic_episode

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.rl_algos import save_policy
from ros_jackal_ext.rl_algos.replay import ReplayBuffer
from ros_jackal_ext.rl_algos.td3 import TD3, TD3Config
from ros_jackal_ext.training import checkpoints as ckpt

CFG = TD3Config(hidden=16, buffer_size=500, bf16=False, seed=1)


def _trained() -> tuple[TD3, ReplayBuffer]:
    td3 = TD3(CFG)
    replay = ReplayBuffer(CFG.buffer_size, (1, 724), 2, gamma=CFG.gamma, n_step=CFG.n_step)
    for seq in range(6):
        e = synthetic_episode(0, seq, "r", length=20)
        replay.add_episode(e.observations, e.actions, e.rewards, e.terminated, e.truncated)
    rng = np.random.default_rng(0)
    for _ in range(5):
        td3.update(replay.sample(32, rng))
    return td3, replay


def _params(td3: TD3) -> dict[str, torch.Tensor]:
    tensors, _ = td3.state_tensors()
    return tensors


def test_save_load_restores_everything_and_keeps_the_newest(tmp_path: Path) -> None:
    td3, replay = _trained()
    rng = np.random.default_rng(5)
    rng.normal(size=3)
    state = {"env_steps": 120, "rng": ckpt.numpy_rng_state(rng), "note": "x"}
    for steps in (40, 80, 120):
        path = ckpt.save_checkpoint(tmp_path, td3, replay, {**state, "env_steps": steps}, keep=2)
    assert sorted(p.name for p in (tmp_path / "checkpoints").iterdir()) == [
        "ckpt_0000000080", "ckpt_0000000120"]
    assert ckpt.latest_checkpoint(tmp_path) == path
    fresh = TD3(CFG)
    restored = ckpt.load_checkpoint(path, fresh)
    for name, value in _params(td3).items():
        assert torch.equal(value, _params(fresh)[name]), name
    assert fresh.num_updates == td3.num_updates
    for name, value in replay.state().items():
        np.testing.assert_array_equal(restored.replay.state()[name], value)
    assert restored.state["note"] == "x"
    again = ckpt.restore_numpy_rng(restored.state["rng"])
    assert again.normal() == rng.normal()


def test_global_torch_rng_continues(tmp_path: Path) -> None:
    td3, replay = _trained()
    torch.manual_seed(7)
    path = ckpt.save_checkpoint(tmp_path, td3, replay, {"env_steps": 1}, keep=1)
    expected = torch.rand(4)
    torch.manual_seed(0)
    ckpt.load_checkpoint(path, TD3(CFG))
    assert torch.equal(torch.rand(4), expected)


def test_a_half_written_checkpoint_is_ignored(tmp_path: Path) -> None:
    td3, replay = _trained()
    good = ckpt.save_checkpoint(tmp_path, td3, replay, {"env_steps": 10}, keep=3)
    (tmp_path / "checkpoints" / ".tmp-ckpt_0000000020").mkdir()
    (tmp_path / "checkpoints" / "ckpt_0000000030").mkdir()  # no state.json: incomplete
    assert ckpt.latest_checkpoint(tmp_path) == good


def test_size_mismatch_is_an_error(tmp_path: Path) -> None:
    td3, replay = _trained()
    path = ckpt.save_checkpoint(tmp_path, td3, replay, {"env_steps": 1}, keep=1)
    with pytest.raises(ConfigError, match="config"):
        ckpt.load_checkpoint(path, TD3(TD3Config(hidden=8, buffer_size=500)))


def test_init_from_checkpoint_or_actor_file(tmp_path: Path) -> None:
    td3, replay = _trained()
    path = ckpt.save_checkpoint(tmp_path, td3, replay, {"env_steps": 1}, keep=1)
    fresh = TD3(TD3Config(hidden=16, buffer_size=500, bf16=False, seed=2))
    assert "checkpoint" in ckpt.load_init_weights(path, fresh)
    for name in ("actor", "critic", "critic_target"):
        for a, b in zip(getattr(td3, name).parameters(), getattr(fresh, name).parameters(),
                        strict=True):
            assert torch.equal(a, b)
    assert fresh.num_updates == 0  # counters and optimisers stay fresh

    actor_file = tmp_path / "actor.safetensors"
    save_policy(actor_file, td3.actor, [-1.0, -3.14], [2.0, 3.14], 0.2)
    other = TD3(TD3Config(hidden=16, buffer_size=500, bf16=False, seed=3))
    critic_before = [p.clone() for p in other.critic.parameters()]
    assert "actor file" in ckpt.load_init_weights(actor_file, other)
    for a, b, c in zip(td3.actor.parameters(), other.actor.parameters(),
                       other.actor_target.parameters(), strict=True):
        assert torch.equal(a, b)
        assert torch.equal(a, c)
    assert all(torch.equal(a, b) for a, b in zip(critic_before, other.critic.parameters(),
                                                  strict=True))
    with pytest.raises(ConfigError, match="--init-from: expected a checkpoint directory"):
        ckpt.load_init_weights(tmp_path / "missing", other)
