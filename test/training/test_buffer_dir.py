from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch
from conftest import synthetic_episode

from ros_jackal_ext.errors import BufferError
from ros_jackal_ext.training.buffer_dir import BufferDir, PublishedActor
from ros_jackal_ext.training.episode_file import EpisodeSpec, write_episode
from ros_jackal_ext.training.ingest import Ingestor

RUN = "run_b"
SPEC = EpisodeSpec(RUN, 1, 724)


def _policy(version: int) -> PublishedActor:
    return PublishedActor(version, {"w": torch.full((3, 2), float(version))},
                  {"exploration_noise": 0.1, "sizes": {"hidden": 3}})


def test_run_and_config_round_trip(tmp_path: Path) -> None:
    buffer = BufferDir(tmp_path)
    assert buffer.read_run() is None
    assert buffer.run_id() is None
    buffer.write_run({"training": {"max_steps": 5}}, RUN)
    assert buffer.read_run() == ({"training": {"max_steps": 5}}, RUN)
    assert not buffer.stop_requested()
    buffer.request_stop("done")
    assert buffer.stop_requested()
    buffer.clear_stop()
    assert not buffer.stop_requested()


def test_policy_versions_publish_load_and_prune(tmp_path: Path) -> None:
    buffer = BufferDir(tmp_path)
    assert buffer.load_policy() is None
    for version in range(1, 6):
        buffer.publish_policy(_policy(version), keep=2)
    loaded = buffer.load_policy()
    assert loaded is not None
    assert loaded.version == 5
    assert torch.equal(loaded.tensors["w"], torch.full((3, 2), 5.0))
    assert loaded.meta == {"exploration_noise": 0.1, "sizes": {"hidden": 3}}
    names = sorted(p.name for p in buffer.policy_dir.iterdir())
    assert names == ["actor_00000004.safetensors", "actor_00000005.safetensors", "latest.json"]


def test_policy_of_a_foreign_format_is_an_error(tmp_path: Path) -> None:
    buffer = BufferDir(tmp_path)
    buffer.publish_policy(_policy(1))
    (buffer.policy_dir / "actor_00000001.safetensors").write_bytes(b"junk")
    with pytest.raises(BufferError, match=r"actor_00000001\.safetensors: expected a complete"):
        buffer.load_policy()


@pytest.mark.parametrize("content", [
    b"",  # empty
    (10**12).to_bytes(8, "little") + b"{}",  # a header longer than the file
    (7).to_bytes(8, "little") + b"not-json",  # a header that is not JSON
    (2).to_bytes(8, "little") + b"[]",  # a JSON header that is not an object
])
def test_a_published_actor_with_a_broken_header_is_one_buffer_error(tmp_path: Path,
                                                                     content: bytes) -> None:
    buffer = BufferDir(tmp_path)
    buffer.publish_policy(_policy(1))
    (buffer.policy_dir / "actor_00000001.safetensors").write_bytes(content)
    with pytest.raises(BufferError, match=r"actor_00000001\.safetensors: expected a complete "
                                          r"safetensors file, got"):
        buffer.load_policy()


def test_next_seq_survives_a_lost_state_file_and_deleted_episodes(tmp_path: Path) -> None:
    buffer = BufferDir(tmp_path)
    assert buffer.next_seq(4) == 0
    for seq in range(3):
        write_episode(buffer.episode_path(4, seq), synthetic_episode(4, seq, RUN))
    assert buffer.next_seq(4) == 3  # no state file: from the files
    buffer.save_actor_state(4, 3)
    ingestor = Ingestor(buffer, SPEC)
    assert len(ingestor.poll()) == 3
    ingestor.commit()  # consumed files are gone now
    (buffer.actor_dir(4) / "state.json").unlink()
    assert buffer.next_seq(4) == 3  # from the learner's ledger.json


def test_temporaries_are_ignored_and_cleaned(tmp_path: Path) -> None:
    buffer = BufferDir(tmp_path)
    folder = buffer.actor_dir(0)
    folder.mkdir()
    (folder / ".tmp-episode_00000000.safetensors.abc").write_bytes(b"half an episode")
    assert buffer.pending(0) == []
    buffer.clean_temporaries(0)
    assert list(folder.iterdir()) == []


def test_exactly_once_across_a_crash_between_checkpoints(tmp_path: Path) -> None:
    """Consume, checkpoint, consume more, crash: a resume re-reads exactly the uncommitted part."""
    buffer = BufferDir(tmp_path)
    for seq in range(4):
        write_episode(buffer.episode_path(0, seq), synthetic_episode(0, seq, RUN))
        write_episode(buffer.episode_path(1, seq), synthetic_episode(1, seq, RUN))
    first = Ingestor(buffer, SPEC)
    seen = [(e.actor_id, e.seq) for e in first.poll(max_steps=30)]  # budget: 3 episodes of 12
    assert seen == [(0, 0), (1, 0), (0, 1)]  # round robin over actors, each in order
    first.commit()
    checkpointed_ledger = dict(first.ledger)
    after = [(e.actor_id, e.seq) for e in first.poll(max_steps=24)]
    assert after == [(1, 1), (0, 2)]
    # the learner dies here: these two are in ingested/ but in no checkpoint
    resumed = Ingestor(buffer, SPEC, checkpointed_ledger)
    resumed.recover()
    rest = [(e.actor_id, e.seq) for e in resumed.poll()]
    assert sorted(seen + rest) == [(a, s) for a in (0, 1) for s in range(4)]
    assert json.loads(buffer.ledger_path.read_text()) == {"0": 3, "1": 3}


def test_duplicates_of_checkpointed_episodes_are_dropped(tmp_path: Path) -> None:
    buffer = BufferDir(tmp_path)
    write_episode(buffer.episode_path(0, 0), synthetic_episode(0, 0, RUN))
    write_episode(buffer.episode_path(0, 1), synthetic_episode(0, 1, RUN))
    ingestor = Ingestor(buffer, SPEC, {0: 0})  # seq 0 is already in the checkpoint
    ingestor.recover()
    assert [e.seq for e in ingestor.poll()] == [1]
    assert not buffer.episode_path(0, 0).exists()
