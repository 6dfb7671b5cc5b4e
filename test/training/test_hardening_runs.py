"""Whole `train` runs a user gets wrong or continues (issue 12, items 2, 6, 12): real processes."""

from __future__ import annotations

import json
import os
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml
from conftest import cli, run_config_dict, synthetic_episode

from ros_jackal_ext.errors import BufferError
from ros_jackal_ext.training.buffer_dir import BufferDir, retry_when_disk_full, storage_errors
from ros_jackal_ext.training.episode_file import write_episode
from ros_jackal_ext.training.learner import progress_path


def _config(tmp_path: Path, world: Path | str, **training: int) -> Path:
    path = tmp_path / "run.yaml"
    data = run_config_dict(Path(world), training=training)
    path.write_text(yaml.safe_dump(data))
    return path


def _train(*args: str, timeout: float) -> tuple[int, str]:
    proc = cli("train", *args)
    try:
        out, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, _ = proc.communicate()
        pytest.fail(f"train hung for {timeout} s:\n{out.decode()[-3000:]}")
    return proc.returncode, out.decode()


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
@pytest.mark.timeout(600)
def test_resume_of_a_finished_run_to_more_steps_finishes(tmp_path: Path,
                                                         arena_world: Path) -> None:
    config = _config(tmp_path, arena_world, max_steps=400)
    dirs = ["--buffer", str(tmp_path / "buffer"), "--logdir", str(tmp_path / "logs")]
    code, out = _train("--config", str(config), "--actors", "2", *dirs, timeout=300)
    assert code == 0, out[-3000:]
    first = json.loads(progress_path(tmp_path / "logs").read_text())
    assert first["phase"] == "finished"
    assert BufferDir(tmp_path / "buffer").stop_requested()

    code, out = _train("--config", str(config), "--actors", "2", *dirs, "--resume",
                       "--max-steps", "800", timeout=300)

    assert code == 0, out[-3000:]
    second = json.loads(progress_path(tmp_path / "logs").read_text())
    assert second["phase"] == "finished"
    assert second["env_steps"] >= 800
    assert second["updates"] > first["updates"]


def test_a_missing_world_fails_before_any_process_starts(tmp_path: Path) -> None:
    config = _config(tmp_path, tmp_path / "no_such.world")
    started = time.monotonic()
    code, out = _train("--config", str(config), "--buffer", str(tmp_path / "buffer"),
                       "--logdir", str(tmp_path / "logs"), timeout=120)
    assert code == 2
    assert "Traceback" not in out
    lines = [line for line in out.splitlines() if line.strip()]
    assert len(lines) == 1, out
    assert f"{config}: env.worlds[0]: expected a loadable world" in lines[0]
    assert time.monotonic() - started < 60
    assert not (tmp_path / "logs").exists()  # no learner, no actor was started


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
@pytest.mark.timeout(600)
def test_the_supervisor_gives_up_after_identical_actor_crashes(tmp_path: Path,
                                                              arena_world: Path) -> None:
    config = _config(tmp_path, arena_world, max_steps=100_000)
    buffer = tmp_path / "buffer"
    buffer.mkdir()
    (tmp_path / "elsewhere").mkdir()
    (buffer / "actor_1").symlink_to(tmp_path / "elsewhere")  # actor 1 refuses it every time
    code, out = _train("--config", str(config), "--actors", "2", "--buffer", str(buffer),
                       "--logdir", str(tmp_path / "logs"), timeout=400)
    assert code == 1, out[-3000:]
    assert "actor 1 crashed 5 times in a row the same way" in out
    assert "expected a directory (not a symlink), got a symlink" in out
    assert list((tmp_path / "elsewhere").iterdir()) == []


# ---------------------------------------------------------------- 12: full and read-only disks
@pytest.fixture
def small_tmpfs(tmp_path: Path) -> Iterator[Path]:
    """A 2 MiB tmpfs (CI runs as root); skipped where it cannot be mounted."""
    mount = tmp_path / "tmpfs"
    mount.mkdir()
    if os.geteuid() != 0 or subprocess.run(
            ["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", str(mount)],
            capture_output=True, check=False).returncode != 0:
        pytest.skip("needs root to mount a tmpfs")
    try:
        yield mount
    finally:
        subprocess.run(["umount", "-l", str(mount)], check=False)


def _fill(mount: Path) -> Path:
    ballast = mount / "ballast"
    with ballast.open("wb") as handle:
        try:
            while True:
                handle.write(b"\0" * 65536)
                handle.flush()
        except OSError:
            pass
    return ballast


def test_an_actor_waits_out_a_full_disk_and_keeps_its_episode(small_tmpfs: Path) -> None:
    import threading

    path = small_tmpfs / "actor_0" / "episode_00000000.safetensors"
    path.parent.mkdir()
    ballast = _fill(small_tmpfs)
    episode = synthetic_episode(0, 0, "run", length=40)  # ~120 kB: does not fit
    threading.Timer(0.6, ballast.unlink).start()  # someone frees space
    started = time.monotonic()
    retry_when_disk_full(lambda: write_episode(path, episode), path, 30.0, retry_s=0.2)
    assert 0.5 < time.monotonic() - started < 10
    assert path.stat().st_size > 100_000
    assert [p.name for p in path.parent.iterdir()] == [path.name]  # no .tmp-* left behind


def test_a_disk_that_stays_full_ends_in_one_line(small_tmpfs: Path) -> None:
    path = small_tmpfs / "episode_00000000.safetensors"
    _fill(small_tmpfs)
    episode = synthetic_episode(0, 0, "run", length=40)
    with pytest.raises(BufferError, match="expected free space to write, got No space left on "
                                          r"device; free space .* --resume"):
        retry_when_disk_full(lambda: write_episode(path, episode), path, 0.5, retry_s=0.1)


def test_a_read_only_buffer_is_one_line_at_once(small_tmpfs: Path) -> None:
    subprocess.run(["mount", "-o", "remount,ro", str(small_tmpfs)], check=True)
    started = time.monotonic()
    with pytest.raises(BufferError, match="expected a writable file system, got a read-only"):
        retry_when_disk_full(lambda: BufferDir(small_tmpfs).write_run({}, "r"), small_tmpfs,
                             60.0)
    assert time.monotonic() - started < 5
    with pytest.raises(BufferError, match="read-only"), storage_errors(small_tmpfs):
        (small_tmpfs / "x").write_text("x")


@pytest.mark.timeout(300)
def test_the_learner_on_a_full_disk_exits_with_one_line(tmp_path: Path, small_tmpfs: Path,
                                                       arena_world: Path) -> None:
    config = _config(tmp_path, arena_world)
    _fill(small_tmpfs)
    proc = subprocess.run(
        [*cli_args(), "learner", "--config", str(config), "--buffer", str(small_tmpfs / "b"),
         "--logdir", str(tmp_path / "logs")], capture_output=True, text=True, timeout=240,
        check=False)
    assert proc.returncode == 2, proc.stderr[-3000:]
    assert "Traceback" not in proc.stderr
    assert "expected free space to write, got No space left on device" in proc.stderr


def cli_args() -> list[str]:
    import sys

    return [sys.executable, "-m", "ros_jackal_ext.cli"]


@pytest.mark.timeout(300)
def test_train_with_a_read_only_logdir_exits_with_one_line(tmp_path: Path, small_tmpfs: Path,
                                                          arena_world: Path) -> None:
    config = _config(tmp_path, arena_world)
    subprocess.run(["mount", "-o", "remount,ro", str(small_tmpfs)], check=True)
    code, out = _train("--config", str(config), "--buffer", str(tmp_path / "buffer"),
                       "--logdir", str(small_tmpfs / "logs"), timeout=240)
    assert code == 2, out[-3000:]
    assert "Traceback" not in out
    assert "expected a writable file system, got a read-only one" in out
