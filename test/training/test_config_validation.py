"""Bad run configs are one-line errors naming the file and the key (issue 12, item 9)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import run_config_dict

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.training.config import (
    check_memory,
    check_run,
    load_run_config,
    replay_bytes,
    run_config_from_dict,
)


def _write(tmp_path: Path, data: dict) -> Path:
    path = tmp_path / "run.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize(("section", "key", "text"), [
    ("td3", "actor_lr", ".nan"), ("td3", "gamma", ".inf"), ("td3", "tau", "-.inf"),
    ("training", "poll_interval_s", ".nan"), ("actors", "disk_full_timeout_s", ".inf"),
    ("actors", "poll_interval_s", ".NaN")])
def test_nan_and_inf_are_rejected_for_floats(tmp_path: Path, arena_world: Path, section: str,
                                             key: str, text: str) -> None:
    data = run_config_dict(arena_world)
    data[section][key] = yaml.safe_load(text)  # what the YAML spelling parses to
    path = _write(tmp_path, data)
    assert text.lower().lstrip("-") in path.read_text().lower()
    with pytest.raises(ConfigError, match=rf"run\.yaml: {section}\.{key}: expected a finite "
                                          rf"float.*, got (nan|inf|-inf)"):
        load_run_config(path)


def test_nan_for_an_integer_is_rejected(tmp_path: Path, arena_world: Path) -> None:
    data = run_config_dict(arena_world, training={"max_steps": float("nan")})
    with pytest.raises(ConfigError, match=r"training\.max_steps: expected an integer"):
        run_config_from_dict(data, where="x.yaml")


def test_non_utf8_bytes_name_the_file_and_offset(tmp_path: Path) -> None:
    path = tmp_path / "run.yaml"
    path.write_bytes(b"td3:\n  gamma: 0.9\xff\xfe\n")
    with pytest.raises(ConfigError, match=r"run\.yaml: expected UTF-8 text, got byte 0xff at "
                                          r"offset 17"):
        load_run_config(path)


def test_a_directory_or_fifo_as_config_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="expected a regular file, got a directory"):
        load_run_config(tmp_path)
    os.mkfifo(tmp_path / "fifo.yaml")
    with pytest.raises(ConfigError, match="expected a regular file, got a FIFO"):
        load_run_config(tmp_path / "fifo.yaml")


def test_a_replay_buffer_larger_than_memory_is_refused_before_allocating(
        tmp_path: Path, arena_world: Path) -> None:
    config = run_config_from_dict(run_config_dict(arena_world, td3={"buffer_size": 1e9}),
                                  where="big.yaml")
    assert replay_bytes(config) == 1_000_000_000 * (4 * 724 + 8 + 9)
    with pytest.raises(ConfigError, match=r"big\.yaml: td3\.buffer_size: expected a replay "
                                          r"buffer that fits in this machine's memory \(1\.0 "
                                          r"GiB\), got 1000000000 rows x 2913 bytes"):
        check_memory(config, where="big.yaml", total=2**30)
    with pytest.raises(ConfigError, match=r"td3\.buffer_size"):
        check_run(config, where="big.yaml")  # no machine has 2.6 TiB of RAM
    small = run_config_from_dict(run_config_dict(arena_world), where="ok.yaml")
    check_run(small, where="ok.yaml")


@pytest.mark.parametrize("case", ["nan", "directory", "buffer"])
def test_the_cli_prints_one_line_and_exits_2(tmp_path: Path, arena_world: Path,
                                             case: str) -> None:
    if case == "directory":
        config = tmp_path
    else:
        extra = {"nan": {"td3": {"actor_lr": float("nan")}},
                 "buffer": {"td3": {"buffer_size": 1e9}}}[case]
        config = _write(tmp_path, run_config_dict(arena_world, **extra))
    done = subprocess.run([sys.executable, "-m", "ros_jackal_ext.cli", "learner", "--config",
                           str(config), "--buffer", str(tmp_path / "b"), "--logdir",
                           str(tmp_path / "l")], capture_output=True, text=True, timeout=120,
                          check=False)
    assert done.returncode == 2
    assert "Traceback" not in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert not (tmp_path / "b").exists()
