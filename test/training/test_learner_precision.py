"""The learner logs and records its precision, and a resumed run keeps it (issue 25)."""

from __future__ import annotations

import json
import logging
from pathlib import Path

import pytest
import torch
from conftest import make_config, synthetic_episode

from ros_jackal_ext.rl_algos import precision
from ros_jackal_ext.training import checkpoints as ckpt
from ros_jackal_ext.training.episode_file import write_episode
from ros_jackal_ext.training.learner import Learner, progress_path


def _measured(fp32: float, bf16: float):
    def measure(config: object, device: torch.device) -> dict[str, float]:
        return {"fp32": fp32, "bf16": bf16}
    return measure


def _train(learner: Learner, seqs: range) -> None:
    buffer = learner.buffer
    buffer.write_run({}, learner.run_id)
    for seq in seqs:
        write_episode(buffer.episode_path(0, seq),
                      synthetic_episode(0, seq, learner.run_id, length=20))
    assert learner.run() is True


def test_auto_is_logged_recorded_and_kept_on_resume(tmp_path: Path, arena_world: Path,
                                                    monkeypatch: pytest.MonkeyPatch,
                                                    caplog: pytest.LogCaptureFixture) -> None:
    monkeypatch.setattr(precision, "native_bf16", lambda device: True)
    monkeypatch.setattr(precision, "measure_rates", _measured(10.0, 20.0))
    buffer, logdir = tmp_path / "buffer", tmp_path / "logs"
    auto = {"bf16": "auto", "hidden": 32, "buffer_size": 50_000, "seed": 3}
    caplog.set_level(logging.INFO)
    first = Learner(make_config(arena_world, td3=auto, training={"max_steps": 400}),
                    buffer, logdir)
    assert first.td3.precision.bf16
    assert any("learner precision: bf16 (td3.bf16 auto: measured bf16 faster; updates/s "
               "bf16 20.0, fp32 10.0;" in r.getMessage() for r in caplog.records)
    _train(first, range(20))
    assert json.loads(progress_path(logdir).read_text())["precision"]["bf16"] is True
    saved = ckpt.saved_precision(logdir)
    assert saved is not None
    assert saved.bf16
    assert saved.rates == {"fp32": 10.0, "bf16": 20.0}

    def never(config: object, device: torch.device) -> dict[str, float]:
        msg = "a resumed auto run must not measure again"
        raise AssertionError(msg)
    monkeypatch.setattr(precision, "measure_rates", never)  # now fp32 would be chosen
    resumed = Learner(make_config(arena_world, td3=auto, training={"max_steps": 800}),
                      buffer, logdir, resume=True)
    assert resumed.td3.precision.bf16
    assert resumed.td3.precision.reason == "resumed (measured bf16 faster)"
    _train(resumed, range(20, 40))
    assert json.loads(progress_path(logdir).read_text())["precision"]["bf16"] is True

    forced = Learner(make_config(arena_world, td3={**auto, "bf16": False},
                                 training={"max_steps": 1200}), buffer, logdir, resume=True)
    assert not forced.td3.precision.bf16  # false forces fp32 over the checkpoint's choice
    assert forced.td3.precision.reason == "set in the config"
