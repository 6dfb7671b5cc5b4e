"""``base:`` in run configs: a variant states only what it changes, and bad chains are errors."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.paths import configs_dir
from ros_jackal_ext.training.config import load_run_config

BASE = """\
env:
  worlds: [world_0.world, world_1.world]
  kwargs: {max_v: 2.0, min_v: -1.0}
td3: {hidden: 128, actor_lr: 3.0e-4}
training: {max_steps: 1000}
"""


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text)
    return path


def test_a_variant_overrides_key_by_key_and_keeps_the_rest(tmp_path: Path) -> None:
    write(tmp_path, "base.yaml", BASE)
    variant = write(tmp_path, "variant.yaml", "base: base.yaml\nenv:\n  kwargs: {max_v: 1.2}\n"
                                              "td3: {hidden: 64}\n")
    config, base = load_run_config(variant), load_run_config(tmp_path / "base.yaml")
    assert config.env.kwargs == {"max_v": 1.2, "min_v": -1.0}
    assert (config.td3.hidden, config.td3.actor_lr) == (64, 3.0e-4)
    assert config.env.worlds == base.env.worlds == ("world_0.world", "world_1.world")
    assert config.training == base.training


def test_lists_are_replaced_whole_and_chains_resolve_from_each_file(tmp_path: Path) -> None:
    (tmp_path / "sub").mkdir()
    write(tmp_path, "base.yaml", BASE)
    write(tmp_path / "sub", "middle.yaml", "base: ../base.yaml\ntraining: {max_steps: 2000}\n")
    top = write(tmp_path, "top.yaml", "base: sub/middle.yaml\nenv: {worlds: [world_5.world]}\n")
    config = load_run_config(top)
    assert config.env.worlds == ("world_5.world",)
    assert config.training.max_steps == 2000
    assert config.env.kwargs == {"max_v": 2.0, "min_v": -1.0}


@pytest.mark.parametrize(("text", "expected"), [
    ("base: missing.yaml\n", "expected an existing run config, got 'missing.yaml'"),
    ("base: 3\n", "expected the file name of another run config, got 3"),
    ("base: ''\n", "expected the file name of another run config"),
    ("base: loop.yaml\n", "without a cycle, got 'loop.yaml' again"),
])
def test_a_bad_base_names_the_file_and_the_key(tmp_path: Path, text: str, expected: str) -> None:
    path = write(tmp_path, "loop.yaml", text)
    with pytest.raises(ConfigError, match="base") as err:
        load_run_config(path)
    assert str(err.value).startswith(f"{path}: base: ")
    assert expected in str(err.value)


def test_a_two_file_cycle_is_an_error_not_a_recursion(tmp_path: Path) -> None:
    write(tmp_path, "a.yaml", "base: b.yaml\n")
    b = write(tmp_path, "b.yaml", "base: a.yaml\n")
    with pytest.raises(ConfigError, match=re.escape("without a cycle, got 'b.yaml' again")):
        load_run_config(b)


def test_the_800k_barn_config_is_td3_barn_trained_twice_as_long() -> None:
    barn = load_run_config(configs_dir() / "td3_barn.yaml")
    long = load_run_config(configs_dir() / "td3_barn_800k.yaml")
    assert long.training.max_steps == 2 * barn.training.max_steps == 800_000
    assert long == barn.with_overrides(max_steps=800_000)
