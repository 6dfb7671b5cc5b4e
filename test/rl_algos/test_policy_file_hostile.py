"""Hostile actor files: one error naming the file and the field, before any network is built."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
import safetensors.torch
import torch

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.rl_algos.nets import Actor, NetSizes
from ros_jackal_ext.rl_algos.serialize import META_KEY, load_policy, save_policy

SIZES = NetSizes(obs_dim=6, hidden=8, laser_beams=4)


@pytest.fixture
def good(tmp_path: Path) -> Path:
    torch.manual_seed(0)
    path = tmp_path / "good.safetensors"
    save_policy(path, Actor(SIZES), [-1.0, -3.0], [2.0, 3.0], 0.2)
    return path


def _variant(good: Path, tmp_path: Path, *, meta: Any = None, edit: dict[str, Any] | None = None,
             tensors: dict[str, torch.Tensor] | None = None) -> Path:
    with safetensors.safe_open(str(good), framework="pt") as handle:
        original = json.loads(handle.metadata()[META_KEY])
        weights = {k: handle.get_tensor(k) for k in handle.keys()}  # noqa: SIM118
    if meta is None:
        meta = original
        for key, value in (edit or {}).items():
            section, _, name = key.partition(".")
            if name:
                meta[section][name] = value
            elif value is None:
                del meta[section]
            else:
                meta[section] = value
    path = tmp_path / "bad.safetensors"
    data = safetensors.torch.save(tensors or weights, metadata={META_KEY: json.dumps(meta)})
    path.write_bytes(data)
    return path


@pytest.mark.timeout(30)
@pytest.mark.parametrize(("case", "field"), [
    ({"meta": [1, 2]}, "metadata"),
    ({"edit": {"sizes": None}}, "metadata.sizes"),
    ({"edit": {"action_low": ["a", "b"]}}, "metadata.action_low"),
    ({"edit": {"action_high": [float("inf"), 3.0]}}, "metadata.action_high"),
    ({"edit": {"sizes.hidden": -4}}, "metadata.sizes.hidden"),
    ({"edit": {"sizes.hidden": 10**9}}, "metadata.sizes.hidden"),
    ({"edit": {"sizes.stack_frame": 10**6}}, "metadata.sizes.stack_frame"),
    ({"edit": {"sizes.encoder_layers": 10**6}}, "metadata.sizes.encoder_layers"),
    ({"edit": {"sizes.hidden": 4096, "sizes.head_layers": 60}}, "encoder"),  # fits the caps,
    ({"edit": {"time_step": 1e-300}}, "time_step"),                            # not the tensors
    ({"edit": {"time_step": 1e9}}, "time_step"),
])
def test_bad_metadata_is_one_line_naming_the_file(good: Path, tmp_path: Path, case: dict[str, Any],
                                                  field: str) -> None:
    bad = _variant(good, tmp_path, **case)
    with pytest.raises(ConfigError) as err:
        load_policy(bad)
    text = str(err.value)
    assert text.startswith(str(bad))
    assert "\n" not in text
    assert field in text


def test_non_finite_weights_are_refused(good: Path, tmp_path: Path) -> None:
    with safetensors.safe_open(str(good), framework="pt") as handle:
        weights = {k: handle.get_tensor(k) for k in handle.keys()}  # noqa: SIM118
    name = sorted(weights)[0]
    weights[name] = weights[name].clone()
    weights[name].view(-1)[0] = float("nan")
    bad = _variant(good, tmp_path, tensors=weights)
    with pytest.raises(ConfigError, match=f"{name}: expected finite weights"):
        load_policy(bad)


def test_the_good_file_still_loads_and_acts(good: Path) -> None:
    policy = load_policy(good)
    assert policy.sizes == SIZES
    action = policy(torch.zeros(6).numpy())
    assert action.shape == (2,)
