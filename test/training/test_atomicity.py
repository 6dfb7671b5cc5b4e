"""A reader never sees a partial episode file, even when the writer is kill -9'ed mid-write."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from ros_jackal_ext.atomic import is_temporary
from ros_jackal_ext.training.buffer_dir import BufferDir
from ros_jackal_ext.training.episode_file import EpisodeSpec, read_episode

RUN = "run_kill"
STEPS = 3000  # about 8.7 MB per file: most of the writer's time is spent writing

WRITER = f"""
import dataclasses, sys
import numpy as np
from ros_jackal_ext.training.buffer_dir import BufferDir
from ros_jackal_ext.training.episode_file import CollectedEpisode, write_episode
buffer = BufferDir(sys.argv[1])
rng = np.random.default_rng(0)
base = CollectedEpisode(observations=rng.uniform(-1, 1, ({STEPS} + 1, 1, 724)).astype(np.float32),
               actions=np.zeros(({STEPS}, 2), np.float32), rewards=np.ones({STEPS}, np.float32),
               terminated=False, truncated=True, actor_id=0, seq=0, run_id="{RUN}", world="w",
               policy_version=0, seed=0, info=dict(success=0, collision=0, time=1, length={STEPS},
               ** {{"return": 1.0}}, distance=0))
seq = buffer.next_seq(0)
print("ready", flush=True)
while True:
    write_episode(buffer.episode_path(0, seq), dataclasses.replace(base, seq=seq))
    seq += 1
"""


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_reader_only_ever_loads_complete_files(tmp_path: Path) -> None:
    buffer = BufferDir(tmp_path)
    spec = EpisodeSpec(RUN, 1, 724)
    loaded: set[int] = set()
    leftovers = 0
    for delay_s in (0.35, 0.5, 0.65, 0.8, 0.95):
        writer = subprocess.Popen([sys.executable, "-c", WRITER, str(tmp_path)],
                                  stdout=subprocess.PIPE)
        assert writer.stdout is not None
        assert writer.stdout.readline().strip() == b"ready"
        deadline = time.monotonic() + delay_s
        while time.monotonic() < deadline:  # read concurrently with the writer
            for seq, path in buffer.pending(0):
                if seq not in loaded:
                    assert read_episode(path, spec).length == STEPS  # raises on a partial file
                    loaded.add(seq)
        writer.send_signal(signal.SIGKILL)
        writer.wait()
        folder = buffer.actor_dir(0)
        leftovers += sum(is_temporary(p) for p in folder.iterdir())
        for seq, path in buffer.pending(0):  # everything with a final name is complete
            read_episode(path, spec)
            loaded.add(seq)
        buffer.clean_temporaries(0)
    assert len(loaded) >= 5
    assert sorted(loaded) == list(range(len(loaded)))  # restarts continued the numbering
    assert leftovers >= 1, "no kill landed mid-write; the test proved nothing"


def test_written_files_get_the_umask_mode_not_mkstemps_0600(tmp_path: Path) -> None:
    """Actors, learner and TensorBoard may be different users of one shared buffer directory."""
    script = (
        "import os, sys; os.umask(int(sys.argv[2], 8))\n"
        "from ros_jackal_ext.atomic import atomic_write_bytes\n"
        "atomic_write_bytes(sys.argv[1], b'weights')\n"
    )
    for umask, expected in (("022", 0o644), ("027", 0o640), ("077", 0o600)):
        target = tmp_path / f"policy_{umask}.safetensors"
        subprocess.run([sys.executable, "-c", script, str(target), umask], check=True)
        assert target.stat().st_mode & 0o777 == expected, umask
        assert target.read_bytes() == b"weights"
