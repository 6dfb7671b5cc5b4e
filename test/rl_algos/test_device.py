"""td3.device: auto falls back to the CPU with one log line, cuda without a GPU is a clear error,
and on a GPU the update runs there while everything it publishes is CPU tensors."""

import logging

import numpy as np
import pytest
import torch

from ros_jackal_ext.config import from_dict
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.rl_algos import TD3, ReplayBuffer, TD3Config
from ros_jackal_ext.rl_algos.td3 import resolve_device

TINY = {"obs_dim": 6, "hidden": 8, "bf16": False}
no_gpu = pytest.mark.skipif(torch.cuda.is_available(), reason="a CUDA GPU is visible")
needs_gpu = pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA GPU")


def filled_buffer() -> ReplayBuffer:
    rng = np.random.default_rng(0)
    buf = ReplayBuffer(200, (1, 6), 2, gamma=0.99, n_step=2)
    for _ in range(8):
        buf.add_episode(rng.random((11, 1, 6), dtype=np.float32), rng.uniform(-1, 1, (10, 2)),
                        rng.normal(size=10), terminated=True, truncated=False)
    return buf


def test_device_must_be_one_of_the_choices():
    with pytest.raises(ConfigError, match="device"):
        from_dict(TD3Config, {**TINY, "device": "tpu"}, where="cfg.yaml", prefix="td3")


@no_gpu
def test_cuda_without_a_gpu_names_the_key():
    with pytest.raises(ConfigError, match=r"td3\.device"):
        TD3(TD3Config(**TINY, device="cuda"))


@no_gpu
def test_auto_falls_back_to_the_cpu_with_one_log_line(caplog):
    with caplog.at_level(logging.INFO, logger="ros_jackal_ext.rl_algos.td3"):
        td3 = TD3(TD3Config(**TINY, device="auto"))
    assert td3.device == torch.device("cpu")
    lines = [r for r in caplog.records if "td3.device" in r.getMessage()]
    assert len(lines) == 1
    assert "CPU" in lines[0].getMessage()


def test_cpu_is_cpu():
    assert resolve_device("cpu") == torch.device("cpu")


@needs_gpu
def test_cuda_update_runs_on_the_gpu_and_publishes_cpu_tensors():
    td3 = TD3(TD3Config(**TINY, device="cuda", bf16=True))
    assert next(td3.critic.parameters()).is_cuda
    rng = np.random.default_rng(1)
    buf = filled_buffer()
    for _ in range(4):
        info = td3.update(buf.sample(16, rng))
    assert np.isfinite(info["Critic_loss"])
    assert all(t.device.type == "cpu" for t in td3.actor_tensors().values())
    tensors, meta = td3.state_tensors()
    assert all(t.device.type == "cpu" for t in tensors.values())
    other = TD3(TD3Config(**TINY, device="cuda", bf16=True))
    other.load_state_tensors(tensors, meta)
    obs = np.zeros(6, dtype=np.float32)
    np.testing.assert_allclose(other.act(obs, 0.0, rng), td3.act(obs, 0.0, rng))


@needs_gpu
def test_cuda_and_cpu_start_from_the_same_initialisation():
    gpu, cpu = TD3(TD3Config(**TINY, device="cuda")), TD3(TD3Config(**TINY, device="cpu"))
    for a, b in zip(gpu.actor_tensors().values(), cpu.actor_tensors().values(), strict=True):
        torch.testing.assert_close(a, b)
