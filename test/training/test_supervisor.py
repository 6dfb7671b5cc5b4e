"""`ros_jackal_ext train`: restarts a killed actor, stops cleanly on Ctrl-C, resumes."""

from __future__ import annotations

import os
import signal
from pathlib import Path

import pytest
import yaml
from conftest import cli, read_progress, run_config_dict, wait_for

from ros_jackal_ext.training import checkpoints as ckpt


def _processes_using(marker: str) -> dict[int, str]:
    """pid -> command line of every live process whose command line mentions ``marker``."""
    found = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                cmdline = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode()
            except OSError:
                continue
            if marker in cmdline and "ros_jackal_ext.cli" in cmdline:
                found[int(entry.name)] = cmdline
    return found


def _setup(tmp_path: Path, world: Path, max_steps: int) -> tuple[Path, Path, Path]:
    config = tmp_path / "run.yaml"
    config.write_text(yaml.safe_dump(run_config_dict(world, training={"max_steps": max_steps})))
    return config, tmp_path / "buffer", tmp_path / "logs"


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_a_killed_actor_is_restarted_and_reported(tmp_path: Path, arena_world: Path) -> None:
    config, buffer, logdir = _setup(tmp_path, arena_world, 3000)
    train = cli("train", "--config", str(config), "--actors", "2", "--buffer", str(buffer),
                "--logdir", str(logdir))
    wait_for(lambda: read_progress(logdir)["env_steps"] > 300, 120, "collection to start")
    actors = {pid: c for pid, c in _processes_using(str(buffer)).items() if " actor " in c}
    victim = next(pid for pid, c in actors.items() if "--id 1" in c)
    os.kill(victim, signal.SIGKILL)
    out, _ = train.communicate(timeout=300)
    text = out.decode()
    assert train.returncode == 0, text[-2000:]
    assert "actor 1 exited with code -9; restarting (restart 1" in text
    assert read_progress(logdir)["env_steps"] >= 3000
    assert _processes_using(str(buffer)) == {}


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_ctrl_c_stops_everything_with_a_checkpoint_then_resume(tmp_path: Path,
                                                               arena_world: Path) -> None:
    config, buffer, logdir = _setup(tmp_path, arena_world, 1_000_000)
    train = cli("train", "--config", str(config), "--actors", "2", "--buffer", str(buffer),
                "--logdir", str(logdir))
    wait_for(lambda: read_progress(logdir)["updates"] > 0, 120, "the first updates")
    assert len(_processes_using(str(buffer))) == 4  # supervisor, learner, 2 actors
    train.send_signal(signal.SIGINT)
    out, _ = train.communicate(timeout=120)
    assert train.returncode == 130, out.decode()[-2000:]
    assert _processes_using(str(buffer)) == {}  # no orphans
    stopped_at = read_progress(logdir)["env_steps"]
    assert read_progress(logdir)["phase"] == "stopped"
    latest = ckpt.latest_checkpoint(logdir)
    assert latest is not None
    assert int(latest.name[5:]) == stopped_at

    resume = cli("train", "--config", str(config), "--actors", "2", "--buffer", str(buffer),
                 "--logdir", str(logdir), "--resume", "--max-steps", str(stopped_at + 600))
    out, _ = resume.communicate(timeout=300)
    text = out.decode()
    assert resume.returncode == 0, text[-2000:]
    assert read_progress(logdir)["env_steps"] >= stopped_at + 600
    assert read_progress(logdir)["phase"] == "finished"
    # the screen says what the learner did, not what the stopped run's progress.json said
    assert f"train: resumed from {latest} at {stopped_at} env steps" in text
    assert "train: learner precision: fp32 (td3.bf16 false: set in the config" in text
    assert "[stopped]" not in text
