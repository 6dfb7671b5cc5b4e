"""One owner per buffer directory, one process per actor id, no orphans, a bounded stop.

Real processes throughout: lock holders are ``ros_jackal_ext`` commands or a two-line Python
child, and they are killed with real signals. Every wait has a timeout.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml
from conftest import cli, read_progress, run_config_dict, wait_for

from ros_jackal_ext.errors import BufferError
from ros_jackal_ext.training.buffer_dir import BufferDir
from ros_jackal_ext.training.config import load_run_config
from ros_jackal_ext.training.episode_file import EpisodeSpec, read_episode
from ros_jackal_ext.training.locks import (
    actor_lock_path,
    adopt_owner,
    owner_alive,
    owner_lock_path,
    take_actor,
    take_owner,
)

HOLD_OWNER = ("import sys, time\n"
              "from ros_jackal_ext.training.locks import take_owner\n"
              "take_owner(sys.argv[1], 'learner')\n"
              "time.sleep(120)\n")


def _record(path: Path) -> dict:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return {}


def _holds(path: Path, pid: int) -> bool:
    return _record(path).get("pid") == pid


@contextlib.contextmanager
def _reaped(*procs: subprocess.Popen) -> Iterator[None]:
    """SIGKILL and reap whatever the test left running."""
    try:
        yield
    finally:
        for proc in procs:
            if proc.poll() is None:
                proc.kill()
            proc.wait(timeout=30)


def _hold_owner(buffer: Path) -> subprocess.Popen:
    """A child that takes the owner lock and sleeps: the cheapest real learner side."""
    proc = subprocess.Popen([sys.executable, "-c", HOLD_OWNER, str(buffer)])
    wait_for(lambda: _holds(owner_lock_path(buffer), proc.pid), 60, "the child to take the lock")
    return proc


def _one_line(output: bytes) -> str:
    lines = output.decode().strip().splitlines()
    assert len(lines) == 1, lines  # no traceback, no progress bar
    assert "Traceback" not in lines[0]
    return lines[0]


def _pids(marker: str, role: str) -> list[int]:
    """Live ``ros_jackal_ext <role>`` processes whose command line mentions ``marker``."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                cmdline = (entry / "cmdline").read_bytes().split(b"\0")
                state = (entry / "stat").read_text().rsplit(")", 1)[1].split()[0]
            except (OSError, IndexError):
                continue
            args = [a.decode(errors="replace") for a in cmdline]
            if (state != "Z" and "ros_jackal_ext.cli" in args and role in args
                    and any(marker in a for a in args)):
                found.append(int(entry.name))
    return found


def _config(tmp_path: Path, world: Path, max_steps: int, **env_kwargs: object) -> Path:
    data = run_config_dict(world, training={"max_steps": max_steps})
    data["env"]["kwargs"].update(env_kwargs)
    config = tmp_path / "run.yaml"
    config.write_text(yaml.safe_dump(data))
    return config


ENDLESS_RESET = {"task_min_distance": 3.0, "task_max_distance": 3.0, "task_max_tries": 10**9}
"""A start and goal exactly 3 m apart: no draw ever fits, so every reset samples for minutes."""


def _train(config: Path, buffer: Path, logdir: Path, *extra: str) -> subprocess.Popen:
    return cli("train", "--config", str(config), "--actors", "2", "--buffer", str(buffer),
               "--logdir", str(logdir), *extra)


# ---------------------------------------------------------------------------------- the locks
def test_a_second_owner_is_refused_naming_the_first_and_free_at_once_after_kill_9(
        tmp_path: Path) -> None:
    buffer = tmp_path / "buffer"
    holder = _hold_owner(buffer)
    with _reaped(holder):
        with pytest.raises(BufferError) as refused:
            take_owner(buffer, "train")
        assert str(refused.value) == (
            f"{buffer}: buffer directory is owned by learner pid {holder.pid} (another "
            "train/learner is running); stop it or choose another --buffer")
        assert owner_alive(buffer)
        holder.send_signal(signal.SIGKILL)
        holder.wait(timeout=30)
        assert not owner_alive(buffer)  # the kernel dropped it: no stale lock to clean up
        with take_owner(buffer, "train"):
            assert _holds(owner_lock_path(buffer), os.getpid())
            assert _record(owner_lock_path(buffer))["role"] == "train"


def test_a_second_learner_command_is_refused_in_one_line(tmp_path: Path,
                                                         arena_world: Path) -> None:
    config, buffer = _config(tmp_path, arena_world, 1000), tmp_path / "buffer"
    holder = _hold_owner(buffer)
    with _reaped(holder):
        learner = cli("learner", "--config", str(config), "--buffer", str(buffer), "--logdir",
                      str(tmp_path / "logs"), "--resume")
        out, _ = learner.communicate(timeout=120)
        assert learner.returncode == 2
        assert _one_line(out) == (
            f"ros_jackal_ext learner: error: {buffer}: buffer directory is owned by learner pid "
            f"{holder.pid} (another train/learner is running); stop it or choose another --buffer")
        assert not (buffer / "run.json").exists()  # refused before anything was written
        assert holder.poll() is None


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_a_second_actor_with_one_id_is_refused_another_id_is_not(tmp_path: Path) -> None:
    buffer = tmp_path / "buffer"
    first = cli("actor", "--buffer", str(buffer), "--id", "2")  # waits for a learner's config
    with _reaped(first):
        wait_for(lambda: _holds(actor_lock_path(buffer, 2), first.pid), 120, "actor 2's lock")
        second = cli("actor", "--buffer", str(buffer), "--id", "2")
        out, _ = second.communicate(timeout=120)
        assert second.returncode == 2
        assert _one_line(out) == (
            f"ros_jackal_ext actor: error: {buffer}: actor 2 is already running (actor pid "
            f"{first.pid}); stop it or choose another --id")
        with take_actor(buffer, 3):  # ids are independent
            pass
        assert first.poll() is None
        first.send_signal(signal.SIGKILL)
        first.wait(timeout=30)
        with take_actor(buffer, 2):  # free at once after kill -9
            assert _holds(actor_lock_path(buffer, 2), os.getpid())
    assert BufferDir(buffer).actor_ids() == []  # actor_2.lock is no actor folder


def test_a_learner_adopts_only_a_descriptor_that_holds_the_owner_lock(tmp_path: Path) -> None:
    buffer = tmp_path / "buffer"
    holder = _hold_owner(buffer)
    other = os.open(tmp_path / "other.lock", os.O_RDWR | os.O_CREAT)
    unlocked = os.open(owner_lock_path(buffer), os.O_RDWR)  # the right file, not the holder's
    with _reaped(holder):
        try:
            with pytest.raises(BufferError, match="--owner-lock-fd: expected an open descriptor"):
                adopt_owner(buffer, other)
            with pytest.raises(BufferError, match=f"owned by learner pid {holder.pid} "):
                adopt_owner(buffer, unlocked)
        finally:
            os.close(other)
            os.close(unlocked)


@pytest.mark.parametrize("kind", ["symlink", "fifo", "directory"])
def test_a_lock_path_that_is_not_a_regular_file_is_a_clear_error(tmp_path: Path,
                                                                 kind: str) -> None:
    buffer = tmp_path / "buffer"
    buffer.mkdir()
    lock, target = owner_lock_path(buffer), tmp_path / "outside.txt"
    if kind == "symlink":
        lock.symlink_to(target)  # dangling: O_CREAT through it would create the target
    elif kind == "fifo":
        os.mkfifo(lock)
    else:
        lock.mkdir()
    expected = {"symlink": "a symlink", "fifo": "a FIFO", "directory": "a directory"}[kind]
    started = time.monotonic()
    with pytest.raises(BufferError) as refused:
        take_owner(buffer, "learner")
    assert time.monotonic() - started < 5  # a FIFO never blocks the open
    assert str(refused.value) == f"{lock}: expected a regular file, got {expected}"
    assert not target.exists()


# ---------------------------------------------------------------------------------- train
@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_a_second_train_resume_starts_nothing_and_loses_nothing(tmp_path: Path,
                                                                arena_world: Path) -> None:
    config, buffer, logdir = (_config(tmp_path, arena_world, 1_000_000), tmp_path / "buffer",
                              tmp_path / "logs")
    first = _train(config, buffer, logdir)
    with _reaped(first):
        wait_for(lambda: read_progress(logdir)["env_steps"] > 0, 180, "the first train to collect")
        actors = sorted(_pids(str(buffer), "actor"))
        assert len(actors) == 2
        second = _train(config, buffer, logdir, "--resume")
        out, _ = second.communicate(timeout=120)
        assert second.returncode == 2
        assert _one_line(out) == (
            f"ros_jackal_ext train: error: {buffer}: buffer directory is owned by learner pid "
            f"{_pids(str(buffer), 'learner')[0]} of train pid {first.pid} (another "
            "train/learner is running); stop it or choose another --buffer")
        assert sorted(_pids(str(buffer), "actor")) == actors  # it started no actor
        wait_for(lambda: read_progress(logdir)["updates"] > 0, 180, "the first train to update")
        first.send_signal(signal.SIGINT)
        out, _ = first.communicate(timeout=120)
        assert first.returncode == 130, out.decode()[-2000:]
    assert read_progress(logdir)["phase"] == "stopped"
    buffer_dir = BufferDir(buffer)
    assert not buffer_dir.quarantine_dir.exists() or not any(buffer_dir.quarantine_dir.iterdir())
    consumed = buffer_dir.read_ledger()
    assert set(consumed) == {0, 1}
    run = load_run_config(buffer_dir.config_path)
    spec = EpisodeSpec(run_id=str(buffer_dir.run_id()), stack=run.td3.stack_frame,
                       obs_dim=run.td3.obs_dim, action_dim=run.td3.action_dim)
    for k in (0, 1):  # every episode consumed once or waiting, none lost or duplicated
        waiting = buffer_dir.pending(k)
        assert [s for s, _ in waiting] == list(range(consumed[k] + 1, buffer_dir.next_seq(k)))
        for seq, path in waiting:
            assert read_episode(path, spec).seq == seq


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_kill_9_of_train_mid_reset_leaves_no_actor_and_frees_the_buffer(
        tmp_path: Path, arena_world: Path) -> None:
    config = _config(tmp_path, arena_world, 1_000_000, **ENDLESS_RESET)
    buffer, logdir = tmp_path / "buffer", tmp_path / "logs"
    train = _train(config, buffer, logdir)
    with _reaped(train):
        for k in (0, 1):
            log = logdir / "logs" / f"actor_{k}.log"
            wait_for(lambda log=log: log.is_file() and "starting at episode 0" in log.read_text(),
                     180, "the actors to start their first reset")
        time.sleep(1.0)  # deep in env.reset: a SIGTERM flag would not be seen for minutes
        assert len(_pids(str(buffer), "actor")) == 2
        train.send_signal(signal.SIGKILL)
        train.wait(timeout=30)
        killed = time.monotonic()
        wait_for(lambda: not _pids(str(buffer), "actor"), 2, "the orphaned actors to exit")
        assert time.monotonic() - killed < 2
        for k in (0, 1):  # the kernel's SIGKILL, not the orphan check (the learner still owns)
            assert "orphan" not in (logdir / "logs" / f"actor_{k}.log").read_text()
        # the learner got SIGTERM: it checkpoints, keeping the buffer until it is done
        wait_for(lambda: not _pids(str(buffer), "learner"), 120, "the learner to stop")
    assert read_progress(logdir)["phase"] == "stopped"
    with take_owner(buffer, "train"):
        pass


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_sigterm_stops_train_within_seconds_with_a_hung_actor(tmp_path: Path,
                                                              arena_world: Path) -> None:
    config, buffer, logdir = (_config(tmp_path, arena_world, 1_000_000), tmp_path / "buffer",
                              tmp_path / "logs")
    train = _train(config, buffer, logdir)
    with _reaped(train):
        wait_for(lambda: read_progress(logdir)["updates"] > 0, 180, "the first updates")
        hung = _pids(str(buffer), "actor")[0]
        os.kill(hung, signal.SIGSTOP)  # it can no longer react to SIGTERM
        started = time.monotonic()
        train.send_signal(signal.SIGTERM)
        out, _ = train.communicate(timeout=60)
        took = time.monotonic() - started
    assert train.returncode == 130, out.decode()[-2000:]
    assert took < 15, took  # actor grace 3 s, then SIGKILL; was 120 s
    assert not _pids(str(buffer), "actor")
    assert not _pids(str(buffer), "learner")
    assert read_progress(logdir)["phase"] == "stopped"  # the learner still checkpointed


# ---------------------------------------------------------------------------------- orphans
def test_a_standalone_actor_exits_once_its_parent_and_the_owner_are_gone(tmp_path: Path) -> None:
    buffer = tmp_path / "buffer"
    owner = _hold_owner(buffer)
    parent = subprocess.Popen(["bash", "-c", f'"{sys.executable}" -m ros_jackal_ext.cli actor '
                               f'--buffer "{buffer}" --id 0 & wait'])
    with _reaped(owner, parent):
        wait_for(lambda: bool(_pids(str(buffer), "actor")), 120, "the actor to start")
        actor = _pids(str(buffer), "actor")[0]
        wait_for(lambda: _holds(actor_lock_path(buffer, 0), actor), 120, "the actor's lock")
        parent.send_signal(signal.SIGKILL)
        parent.wait(timeout=30)
        time.sleep(1.5)
        assert _pids(str(buffer), "actor") == [actor]  # a live learner side still needs it
        owner.send_signal(signal.SIGKILL)
        owner.wait(timeout=30)
        gone = time.monotonic()
        wait_for(lambda: not _pids(str(buffer), "actor"), 3, "the orphaned actor to exit")
        assert time.monotonic() - gone < 2
