"""run_parallel.sh: one learner and N actors on one buffer directory; Ctrl-C stops them all.

Apptainer is not installable here, so runtime_standin/apptainer plays `apptainer run`: it records
each container's options and execs the app's real command from this checkout. That checks what the
script is responsible for (who gets which namespace flags and binds, process lifetime, signals);
the namespaces themselves are apptainer's job and are not exercised here.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import time
from pathlib import Path

import pytest

from ros_jackal_ext.training.buffer_dir import BufferDir

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "singularity" / "run_parallel.sh"
STANDIN = Path(__file__).with_name("runtime_standin")
CONFIG = Path(__file__).with_name("tiny_run.yaml")
ISOLATION = "-n --network=none -p -i"


def launch(tmp_path: Path, actors: int, max_steps: int, *, learner_gpu: bool = False
           ) -> subprocess.Popen[str]:
    image = tmp_path / "ros_jackal_ext.sif"
    image.write_bytes(b"stand-in image")
    env = {**os.environ, "PATH": f"{STANDIN}:{os.environ['PATH']}",
           "STANDIN_LOG": str(tmp_path / "containers.txt"), "STANDIN_REPO": str(REPO),
           "LOGDIR": str(tmp_path / "logging"), "LEARNER_GPU": "1" if learner_gpu else "0"}
    # its own session, so the test can send Ctrl-C to the whole process group as a terminal does
    # As from a terminal: SIGINT at its default. The test process may ignore it by now (a library
    # earlier in the suite can), and bash can never trap a signal ignored at its start.
    return subprocess.Popen([str(SCRIPT), str(image), str(tmp_path / "buffer"), str(actors), "--",
                             "--config", str(CONFIG), "--max-steps", str(max_steps)],
                            env=env, start_new_session=True, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def containers(tmp_path: Path) -> dict[str, tuple[int, str]]:
    """``{"learner": (pid, options), "actor 0": ...}`` as the stand-in recorded them."""
    found = {}
    for line in (tmp_path / "containers.txt").read_text().splitlines():
        pid, app, options, args = line.split("|")
        name = app if app == "learner" else f"actor {args.split('--id ')[1].split()[0]}"
        found[name] = (int(pid), options)
    return found


def alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_learner_and_isolated_actors_share_the_buffer_and_finish(tmp_path: Path) -> None:
    proc = launch(tmp_path, actors=2, max_steps=800, learner_gpu=True)
    out, _ = proc.communicate(timeout=300)
    assert proc.returncode == 0, out
    buffer = (tmp_path / "buffer").resolve()
    started = containers(tmp_path)
    assert sorted(started) == ["actor 0", "actor 1", "learner"]
    learner_options = started["learner"][1]
    assert ISOLATION not in learner_options
    assert f"-B {buffer}" in learner_options
    assert learner_options.startswith("--nv")  # LEARNER_GPU=1: the learner gets the GPU ...
    for name in ("actor 0", "actor 1"):
        assert "--nv" not in started[name][1]  # ... and the actors never do
        assert started[name][1].startswith(ISOLATION)
        assert f"-B {buffer}" in started[name][1]
    assert all(not alive(pid) for pid, _ in started.values())
    assert BufferDir(buffer).stop_requested()
    assert set(BufferDir(buffer).read_ledger()) == {0, 1}  # both actors' episodes were consumed
    logs = tmp_path / "logging" / "containers"
    assert {p.name for p in logs.iterdir()} == {"learner.log", "actor_0.log", "actor_1.log"}


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_ctrl_c_stops_every_container_cleanly(tmp_path: Path) -> None:
    proc = launch(tmp_path, actors=2, max_steps=1_000_000)
    buffer = BufferDir(tmp_path / "buffer")
    try:
        deadline = time.monotonic() + 120
        while not (buffer.ledger_path.exists() and len(buffer.read_ledger()) == 2):
            assert proc.poll() is None, proc.communicate()[0]
            assert time.monotonic() < deadline, "no episodes ingested from both actors"
            time.sleep(0.2)
        os.killpg(proc.pid, signal.SIGINT)
        out, _ = proc.communicate(timeout=90)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130, out
    assert "stopping 3 containers" in out
    assert all(not alive(pid) for pid, _ in containers(tmp_path).values())
    assert all("--nv" not in options for _, options in containers(tmp_path).values())
    # a clean stop: the learner wrote its final progress on the way out (SIGKILL would not)
    progress = json.loads((tmp_path / "logging" / "progress.json").read_text())
    assert progress["phase"] == "stopped"
