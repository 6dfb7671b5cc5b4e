"""What a hostile or unlucky user does to the buffer directory (issue 12, items 1-4, 7, 8, 13).

Real special files throughout: FIFOs from os.mkfifo, symlinks from os.symlink, sparse files from
truncate. A test that would hang on a regression is bounded by pytest-timeout.
"""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

import numpy as np
import pytest
from conftest import synthetic_episode

from ros_jackal_ext.errors import BufferError
from ros_jackal_ext.training import actor as actor_mod
from ros_jackal_ext.training.buffer_dir import BufferDir, PublishedActor
from ros_jackal_ext.training.config import ActorsSection, RunConfig
from ros_jackal_ext.training.episode_file import EpisodeSpec, read_episode, write_episode
from ros_jackal_ext.training.ingest import Ingestor

RUN = "run_h"
SPEC = EpisodeSpec(run_id=RUN, stack=1, obs_dim=724)


def _buffer(tmp_path: Path) -> BufferDir:
    buffer = BufferDir(tmp_path / "buffer")
    buffer.write_run({}, RUN)
    return buffer


def _write(buffer: BufferDir, actor: int, seqs: range) -> list[float]:
    rewards: list[float] = []
    for seq in seqs:
        episode = synthetic_episode(actor, seq, RUN, length=6)
        write_episode(buffer.episode_path(actor, seq), episode)
        rewards.extend(episode.rewards.tolist())
    return rewards


def _quarantined(buffer: BufferDir) -> list[str]:
    return sorted(p.name for p in buffer.quarantine_dir.iterdir()
                  if not p.name.endswith(".reason.json"))


def _reason(buffer: BufferDir, name: str) -> str:
    return json.loads((buffer.quarantine_dir / f"{name}.reason.json").read_text())["reason"]


# ---------------------------------------------------------------- 1: a stray file far ahead
def test_a_corrupt_file_far_ahead_neither_skips_nor_deletes_genuine_episodes(
        tmp_path: Path) -> None:
    buffer = _buffer(tmp_path)
    ingestor = Ingestor(buffer, SPEC)
    written = _write(buffer, 1, range(5))
    buffer.episode_path(1, 45).write_bytes(b"not an episode")  # stray, 40 ahead of the actor
    consumed = ingestor.poll()
    written += _write(buffer, 1, range(5, 45))  # the actor carries on below the stray number
    while batch := ingestor.poll():
        consumed += batch

    assert [e.seq for e in consumed] == list(range(45))  # every genuine one, once, in order
    assert [r for e in consumed for r in e.rewards.tolist()] == written
    assert ingestor.quarantined == 1
    assert _quarantined(buffer) == ["actor_1__episode_00000045.safetensors"]
    assert ingestor.ledger == {1: 44}  # the stray did not move it
    assert len(buffer.ingested(1)) == 45  # nothing deleted: all wait for a checkpoint


def test_an_actor_never_overwrites_nor_crashes_on_a_stray_file_at_its_number(
        tmp_path: Path) -> None:
    buffer = _buffer(tmp_path)
    buffer.prepare_actor_dir(0)
    stray = buffer.episode_path(0, 3)
    stray.write_bytes(b"stray")
    config = RunConfig(actors=ActorsSection(disk_full_timeout_s=0.0))
    assert actor_mod._free_seq(buffer, 0, 3) == 4  # before a rollout: skip the taken number
    # a stray that appears during the rollout: the episode moves to the next free number
    buffer.episode_path(0, 4).write_bytes(b"stray too")
    next_seq = actor_mod._publish(buffer, synthetic_episode(0, 3, RUN), config, lambda: False)
    assert next_seq == 6
    assert stray.read_bytes() == b"stray"
    assert read_episode(buffer.episode_path(0, 5), SPEC).seq == 5  # renumbered inside too


def test_a_quarantined_name_taken_twice_keeps_both_files(tmp_path: Path) -> None:
    buffer = _buffer(tmp_path)
    ingestor = Ingestor(buffer, SPEC)
    for content in (b"first", b"second"):
        buffer.episode_path(2, 7).parent.mkdir(parents=True, exist_ok=True)
        buffer.episode_path(2, 7).write_bytes(content)
        ingestor.poll()
    names = _quarantined(buffer)
    assert names == ["actor_2__episode_00000007.safetensors",
                     "actor_2__episode_00000007.safetensors.1"]
    assert {(buffer.quarantine_dir / n).read_bytes() for n in names} == {b"first", b"second"}


# ---------------------------------------------------------------- 2: stop.json generations
def test_a_stop_json_is_stale_once_newer_weights_exist(tmp_path: Path) -> None:
    import torch

    buffer = _buffer(tmp_path)
    weights = {"w": torch.zeros(2)}
    buffer.publish_policy(PublishedActor(7, weights, {}))
    buffer.request_stop("reached 9000 env steps", 7)
    assert buffer.stop_requested()
    buffer.publish_policy(PublishedActor(8, weights, {}))  # a resumed learner's first publication
    assert not buffer.stop_requested()
    buffer.request_stop("reached 14000 env steps", 8)
    assert buffer.stop_requested()
    buffer.stop_path.write_text("{garbage")
    assert not buffer.stop_requested()  # reported, and no actor exits on it
    buffer.stop_path.write_text(json.dumps({"policy_version": [1]}))
    assert not buffer.stop_requested()


# ---------------------------------------------------------------- 3: special files
@pytest.mark.timeout(60)
def test_fifos_and_symlinks_to_fifos_are_quarantined_without_being_opened(
        tmp_path: Path) -> None:
    buffer = _buffer(tmp_path)
    ingestor = Ingestor(buffer, SPEC)
    _write(buffer, 0, range(2))
    os.mkfifo(buffer.episode_path(0, 2))
    fifo = tmp_path / "outside_fifo"
    os.mkfifo(fifo)
    buffer.episode_path(0, 3).symlink_to(fifo)
    buffer.episode_path(0, 4).mkdir()  # a folder named like an episode
    _write(buffer, 0, range(5, 7))

    assert [e.seq for e in ingestor.poll()] == [0, 1, 5, 6]  # returns: nothing blocked

    assert ingestor.quarantined == 3
    moved = buffer.quarantine_dir
    assert stat.S_ISFIFO(os.lstat(moved / "actor_0__episode_00000002.safetensors").st_mode)
    assert (moved / "actor_0__episode_00000003.safetensors").is_symlink()  # the link moved ...
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)  # ... its target stayed where it was
    assert "expected a regular file, got a FIFO" in _reason(
        buffer, "actor_0__episode_00000002.safetensors")
    assert "expected a regular file, got a symlink" in _reason(
        buffer, "actor_0__episode_00000003.safetensors")
    assert "got a directory" in _reason(buffer, "actor_0__episode_00000004.safetensors")


@pytest.mark.timeout(60)
def test_every_reader_of_the_protocol_refuses_a_fifo(tmp_path: Path) -> None:
    buffer = _buffer(tmp_path)
    os.mkfifo(tmp_path / "episode.safetensors")
    with pytest.raises(BufferError, match="expected a regular file, got a FIFO"):
        read_episode(tmp_path / "episode.safetensors", SPEC)
    buffer.prepare_actor_dir(0)
    os.mkfifo(buffer.actor_dir(0) / "state.json")
    os.mkfifo(buffer.ledger_path)
    _write(buffer, 0, range(3))
    assert buffer.next_seq(0) == 3  # recovered from the files on disk
    assert buffer.actor_round(0) == (-1, 0)
    buffer.policy_dir.mkdir()
    os.mkfifo(buffer.policy_dir / "actor_00000001.safetensors")
    (buffer.policy_dir / "latest.json").write_text(
        json.dumps({"version": 1, "file": "actor_00000001.safetensors"}))
    with pytest.raises(BufferError, match="expected a regular file, got a FIFO"):
        buffer.load_policy()
    buffer.run_path.unlink()
    os.mkfifo(buffer.run_path)
    with pytest.raises(BufferError, match=r"run\.json: expected a regular file, got a FIFO"):
        buffer.run_id()


@pytest.mark.timeout(400)
@pytest.mark.parametrize("command", ["evaluate", "analyze"])
def test_cli_inputs_that_are_fifos_are_rejected_in_one_line(tmp_path: Path, arena_world: Path,
                                                            command: str) -> None:
    import subprocess
    import sys

    fifo = tmp_path / ("input.safetensors" if command == "evaluate" else "input.bag")
    os.mkfifo(fifo)
    paths = tmp_path / "paths.yaml"
    paths.write_text("world: race\npaths:\n  - {name: p1, start: [0, 0, 0], goal: [1, 1], "
                     "optimal_distance: 1.5}\n")
    args = {"evaluate": ["evaluate", "--model", str(fifo), "--paths", str(paths), "--out",
                         str(tmp_path / "out")],
            "analyze": ["analyze", str(fifo), "--out", str(tmp_path / "out"), "--goal", "1",
                        "1", "--world", str(arena_world)]}[command]
    done = subprocess.run([sys.executable, "-m", "ros_jackal_ext.cli", *args],
                          capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 2, done.stderr[-2000:]
    assert "Traceback" not in done.stderr
    assert "expected a regular file, got a FIFO" in done.stderr


# ---------------------------------------------------------------- 4: symlinked folders
def test_a_symlinked_actor_folder_never_moves_files_from_outside(tmp_path: Path) -> None:
    buffer = _buffer(tmp_path)
    outside = tmp_path / "outside"
    outside.mkdir()
    for seq in range(3):
        write_episode(outside / f"episode_{seq:08d}.safetensors", synthetic_episode(5, seq, RUN))
    (outside / ".tmp-keep").write_bytes(b"precious")
    buffer.actor_dir(5).symlink_to(outside)
    ingestor = Ingestor(buffer, SPEC)

    assert ingestor.poll() == []
    assert buffer.actor_ids() == []
    ingestor.commit()
    ingestor.recover()
    buffer.clean_temporaries(5)
    assert sorted(p.name for p in outside.iterdir()) == [
        ".tmp-keep", "episode_00000000.safetensors", "episode_00000001.safetensors",
        "episode_00000002.safetensors"]
    with pytest.raises(BufferError, match=r"expected a directory \(not a symlink\), got a symlink"):
        buffer.prepare_actor_dir(5)  # the actor refuses to write through it


def test_a_symlinked_ingested_folder_is_set_aside_not_written_through(tmp_path: Path) -> None:
    buffer = _buffer(tmp_path)
    outside = tmp_path / "outside"
    outside.mkdir()
    _write(buffer, 0, range(2))
    (buffer.actor_dir(0) / "ingested").symlink_to(outside)
    episodes = Ingestor(buffer, SPEC).poll()
    assert [e.seq for e in episodes] == [0, 1]
    assert list(outside.iterdir()) == []
    assert buffer.actor_dir(0).joinpath("ingested").is_dir()
    assert not buffer.actor_dir(0).joinpath("ingested").is_symlink()
    assert (buffer.quarantine_dir / "actor_0__ingested").is_symlink()


def test_a_symlinked_quarantine_folder_is_an_error_not_a_move(tmp_path: Path) -> None:
    buffer = _buffer(tmp_path)
    outside = tmp_path / "outside"
    outside.mkdir()
    buffer.quarantine_dir.symlink_to(outside)
    buffer.prepare_actor_dir(0)
    buffer.episode_path(0, 0).write_bytes(b"bad")
    with pytest.raises(BufferError, match=r"quarantine: expected a directory"):
        Ingestor(buffer, SPEC).poll()
    assert list(outside.iterdir()) == []


# ---------------------------------------------------------------- 13: names
def test_a_name_ending_in_a_newline_is_not_an_episode(tmp_path: Path) -> None:
    buffer = _buffer(tmp_path)
    _write(buffer, 0, range(1))
    good = buffer.episode_path(0, 0)
    good.rename(str(good) + "\n")
    (buffer.root / "actor_9\n").mkdir()
    assert buffer.pending(0) == []
    assert buffer.actor_ids() == [0]


# ---------------------------------------------------------------- 7: declared sizes
def _sparse_episode(path: Path, steps: int) -> None:
    """A header that declares ``steps`` steps, and a sparse file of exactly that size."""
    header = {"__metadata__": {"format": "ros_jackal_ext.episode", "version": "1",
                               "episode": "{}"}}
    offset = 0
    for name, shape in (("actions", [steps, 2]), ("observations", [steps + 1, 1, 724]),
                        ("rewards", [steps])):
        size = 4 * int(np.prod(shape))
        header[name] = {"dtype": "F32", "shape": shape, "data_offsets": [offset, offset + size]}
        offset += size
    text = json.dumps(header).encode()
    with path.open("wb") as handle:
        handle.write(len(text).to_bytes(8, "little") + text)
        handle.truncate(8 + len(text) + offset)


@pytest.mark.timeout(60)
def test_a_sparse_file_declaring_a_huge_episode_is_refused_before_reading(
        tmp_path: Path) -> None:
    import resource

    path = tmp_path / "episode_00000000.safetensors"
    _sparse_episode(path, 2_000_000)  # 5.8 GB declared, a few hundred bytes on disk
    assert path.stat().st_size > 5e9
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with pytest.raises(BufferError, match=r"actions: expected at most 49999 steps .*2000000"):
        read_episode(path, EpisodeSpec(RUN, 1, 724, max_steps=49_999))
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before < 100_000  # < 100 MB


def test_an_episode_longer_than_the_replay_buffer_is_quarantined(tmp_path: Path) -> None:
    buffer = _buffer(tmp_path)
    _write(buffer, 0, range(2))  # 6 steps each
    ingestor = Ingestor(buffer, EpisodeSpec(RUN, 1, 724, max_steps=5))
    assert ingestor.poll() == []
    assert ingestor.quarantined == 2
    assert "actions: expected at most 5 steps" in _reason(
        buffer, "actor_0__episode_00000000.safetensors")


def test_a_header_that_lies_about_its_offsets_is_quarantined(tmp_path: Path) -> None:
    path = tmp_path / "e.safetensors"
    _sparse_episode(path, 10)
    with path.open("r+b") as handle:  # cut the data short: declared sizes exceed the file
        handle.truncate(path.stat().st_size - 4)
    with pytest.raises(BufferError, match="expected a complete safetensors file"):
        read_episode(path, SPEC)


# ---------------------------------------------------------------- 8: corrupt state files
def test_corrupt_actor_and_learner_files_are_recovered_from_disk(
        tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    import torch

    buffer = _buffer(tmp_path)
    _write(buffer, 0, range(4))
    state = buffer.actor_dir(0) / "state.json"
    state.write_text("\x00\xffgarbage")
    buffer.ledger_path.write_text("[1, 2")
    assert buffer.next_seq(0) == 4
    assert buffer.actor_round(0) == (-1, 0)
    assert buffer.read_ledger() == {}
    assert str(state) in caplog.text
    assert str(buffer.ledger_path) in caplog.text
    state.write_text(json.dumps({"next_seq": "many"}))
    assert buffer.next_seq(0) == 4
    for version in (1, 2):
        buffer.publish_policy(PublishedActor(version, {"w": torch.full((2,), float(version))}, {}))
    (buffer.policy_dir / "latest.json").write_text("{")
    assert buffer.latest_policy_version() == 2  # the newest weights on disk
    assert float(buffer.load_policy().tensors["w"][0]) == 2.0
    buffer.run_path.write_text("not json")
    with pytest.raises(BufferError, match=r"run\.json: expected a JSON file"):
        buffer.run_id()


def test_resume_with_a_corrupt_run_json_takes_the_run_id_from_the_checkpoint(
        tmp_path: Path) -> None:
    from ros_jackal_ext.rl_algos.replay import ReplayBuffer
    from ros_jackal_ext.rl_algos.td3 import TD3, TD3Config
    from ros_jackal_ext.training import checkpoints as ckpt

    buffer = _buffer(tmp_path)
    td3 = TD3(TD3Config(hidden=8, buffer_size=100, bf16=False))
    replay = ReplayBuffer(100, (1, 724), 2, gamma=0.99, n_step=1)
    ckpt.save_checkpoint(tmp_path / "logs", td3, replay, {"env_steps": 5, "run_id": RUN},
                         keep=2)
    stale = tmp_path / "logs" / "checkpoints" / ".tmp-ckpt_0000000099"
    stale.mkdir()
    (stale / "replay.safetensors").write_bytes(b"half")
    buffer.run_path.write_text("{broken")
    assert ckpt.run_id_for_resume(buffer, tmp_path / "logs") == RUN
    assert not stale.exists()  # stale temporary checkpoints are cleaned on resume
    newest = tmp_path / "logs" / "checkpoints" / "ckpt_0000000009"
    newest.mkdir()
    (newest / "state.json").write_text("{corrupt")
    assert ckpt.latest_checkpoint(tmp_path / "logs").name == "ckpt_0000000005"


def test_a_symlinked_policy_folder_is_an_error_not_written_through(tmp_path: Path) -> None:
    import torch

    buffer = _buffer(tmp_path)
    outside = tmp_path / "outside"
    outside.mkdir()
    (outside / "actor_00000001.safetensors").write_bytes(b"someone else's")
    buffer.policy_dir.symlink_to(outside)
    for version in range(2, 4):  # publishing would also prune old versions out there
        with pytest.raises(BufferError, match=r"policy: expected a directory \(not a symlink\)"):
            buffer.publish_policy(PublishedActor(version, {"w": torch.zeros(1)}, {}), keep=1)
    assert sorted(p.name for p in outside.iterdir()) == ["actor_00000001.safetensors"]


def test_a_corrupt_checkpoint_is_a_clear_error(tmp_path: Path) -> None:
    from ros_jackal_ext.errors import ConfigError
    from ros_jackal_ext.rl_algos.replay import ReplayBuffer
    from ros_jackal_ext.rl_algos.td3 import TD3, TD3Config
    from ros_jackal_ext.training import checkpoints as ckpt

    td3 = TD3(TD3Config(hidden=8, buffer_size=100, bf16=False))
    path = ckpt.save_checkpoint(tmp_path, td3, ReplayBuffer(100, (1, 724), 2, gamma=0.99,
                                                            n_step=1),
                                {"env_steps": 5, "run_id": RUN}, keep=2)
    (path / "replay.safetensors").write_bytes(b"\x00" * 20)
    with pytest.raises(ConfigError, match=r"expected complete model\.safetensors and replay"):
        ckpt.load_checkpoint(path, td3)


def test_a_forged_valid_episode_far_ahead_costs_quarantine_never_deletion(
        tmp_path: Path) -> None:
    """The threat model's known limit: a *valid* forgery moves the ledger; nothing is deleted."""
    buffer = _buffer(tmp_path)
    ingestor = Ingestor(buffer, SPEC)
    write_episode(buffer.episode_path(0, 30), synthetic_episode(0, 30, RUN))  # the forgery
    assert [e.seq for e in ingestor.poll()] == [30]
    _write(buffer, 0, range(3))  # the real actor, below the forged number
    assert ingestor.poll() == []
    assert _quarantined(buffer) == [f"actor_0__episode_{s:08d}.safetensors" for s in range(3)]
    assert "expected a sequence number above 30 (the ledger), got 0" in _reason(
        buffer, "actor_0__episode_00000000.safetensors")


def test_a_poll_that_fails_midway_counts_nothing_it_did_not_hand_over(tmp_path: Path) -> None:
    """A full disk while writing ledger.json must not let a checkpoint claim unread episodes."""
    buffer = _buffer(tmp_path)
    _write(buffer, 0, range(3))
    buffer.ledger_path.mkdir()  # the ledger cannot be replaced: write_ledger raises OSError
    ingestor = Ingestor(buffer, SPEC, {0: -1})
    with pytest.raises(OSError, match="Is a directory"):
        ingestor.poll()
    assert ingestor.ledger == {0: -1}  # nothing handed over, nothing counted
    assert [s for s, _ in buffer.ingested(0)] == [0, 1, 2]
    buffer.ledger_path.rmdir()
    resumed = Ingestor(buffer, SPEC, ingestor.ledger)  # what a checkpoint would have held
    resumed.recover()
    assert [e.seq for e in resumed.poll()] == [0, 1, 2]
