"""Chaos: a training run under a seeded schedule of kills, strays, special files and a full disk.

One learner and two actors run as real ``ros_jackal_ext`` processes over a buffer directory on
a small tmpfs (where this user may mount one; CI runs as root). A seeded schedule, keyed on the
learner's env steps so that it does not depend on the machine's speed, then

* ``kill -9``\\ s a random actor (restarted after a pause) or the learner (restarted with
  ``--resume``), some of them right after garbling the actor's ``state.json`` or ``ledger.json``;
* drops corrupt files far ahead of an actor, truncated copies of real episodes, FIFOs, symlinks
  to FIFOs and to files outside the buffer, and folders named like episodes;
* fills the tmpfs for a few seconds and frees it (actors wait it out; a learner that hits it
  exits with its one-line error and is resumed).

A watcher thread hard-links every regular episode file the moment it appears (the links keep
the content alive whatever the learner deletes). At the end every real episode must be in the
final checkpoint's replay buffer exactly once, or still pending in its actor's folder, by content
hash; no real episode may be quarantined; and every process must have exited by itself.

CI runs 2 schedules; ``pytest -m long`` runs the 20-schedule run (marker ``long``; seeds
100-119, or ``ROS_JACKAL_EXT_CHAOS_SEEDS=first-last`` to split it over parallel runs), whose
result table is in docs/buffer_protocol.md.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import signal
import stat
import subprocess
import sys
import threading
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from conftest import run_config_dict

from ros_jackal_ext.training import checkpoints as ckpt
from ros_jackal_ext.training.buffer_dir import BufferDir
from ros_jackal_ext.training.episode_file import EpisodeSpec, read_episode
from ros_jackal_ext.training.learner import progress_path

MAX_STEPS = 1000
EVENTS = ("kill_actor", "kill_learner", "stray_ahead", "truncated_copy", "fifo", "symlink_fifo",
          "symlink_outside", "folder", "garbage_state", "garbage_ledger", "fill_disk")
STALL_S = 300.0
"""A schedule has hung when neither env steps, episode files nor the processes' logs advance for
this long (a busy machine slows a run down, but a hung process also stops logging)."""
RUN_TIMEOUT_S = 3600.0
EXIT_TIMEOUT_S = 300.0
FULL_DISK_LINES = ("expected free space to write", "expected a writable file system")


def _hash(observations: np.ndarray, actions: np.ndarray, rewards: np.ndarray) -> str:
    digest = hashlib.sha256()
    for array in (observations, actions, rewards):
        digest.update(np.ascontiguousarray(array, dtype=np.float32).tobytes())
    return digest.hexdigest()


class Witness(threading.Thread):
    """Hard-links every regular episode file into ``witness/`` as soon as it is seen."""

    def __init__(self, buffer: Path) -> None:
        super().__init__(daemon=True)
        self.buffer = buffer
        self.folder = buffer / "witness"
        self.folder.mkdir()
        self.seen: set[int] = set()
        self.done = threading.Event()

    def run(self) -> None:
        while not self.done.is_set():
            self.scan()
            time.sleep(0.003)
        self.scan()

    def scan(self) -> None:
        for actor in self.buffer.glob("actor_*"):
            for folder in (actor, actor / "ingested"):
                with contextlib.suppress(OSError):
                    for entry in os.scandir(folder):
                        if not entry.name.startswith("episode_"):
                            continue
                        with contextlib.suppress(OSError):
                            info = entry.stat(follow_symlinks=False)
                            if stat.S_ISREG(info.st_mode) and info.st_ino not in self.seen:
                                os.link(entry.path, self.folder / f"{actor.name}__{info.st_ino}")
                                self.seen.add(info.st_ino)


@dataclass
class Outcome:
    """What one schedule did and found (one row of the table in docs/buffer_protocol.md)."""

    seed: int
    events: Counter[str] = field(default_factory=Counter)
    episodes: int = 0
    in_replay: int = 0
    pending: int = 0
    quarantined: int = 0
    learner_starts: int = 0
    actor_starts: int = 0
    disk_full_exits: int = 0
    seconds: float = 0.0


class Chaos:
    """Runs one schedule: starts, kills and restarts the processes, plays the events."""

    def __init__(self, root: Path, buffer: Path, world: Path, seed: int) -> None:
        self.root, self.buffer_path, self.seed = root, buffer, seed
        self.buffer = BufferDir(buffer)
        self.logdir = root / "logs"
        self.logs = root / "proc_logs"
        self.logs.mkdir()
        self.outside = root / "outside"
        self.outside.mkdir()
        (self.outside / "precious.txt").write_text("never moved")
        os.mkfifo(self.outside / "fifo")
        self.config = root / "run.yaml"
        data = run_config_dict(world, training={
            "max_steps": MAX_STEPS, "pre_collect": 100, "collect_per_step": 100,
            "update_per_step": 10, "checkpoint_interval": 2}, td3={"buffer_size": 20_000},
            actors={"max_pending": 3})  # few pending: the learner reaches the planted strays
        self.config.write_text(yaml.safe_dump(data))
        self.rng = np.random.default_rng(seed)
        self.learner: subprocess.Popen[bytes] | None = None
        self.actors: dict[int, subprocess.Popen[bytes]] = {}
        self.killed: set[int] = set()
        self.restart_at: dict[int, float] = {}
        self.strays: set[int] = set()  # inodes of the files this schedule planted
        self.outcome = Outcome(seed)
        self.ballast: Path | None = None
        self.free_at = 0.0
        self.learner_waits_for_space = False
        self.fill_possible = False

    # ------------------------------------------------------------------ processes
    def _spawn(self, name: str, *args: str) -> subprocess.Popen[bytes]:
        with (self.logs / f"{name}.log").open("ab") as log:
            return subprocess.Popen([sys.executable, "-m", "ros_jackal_ext.cli", *args],
                                    stdout=log, stderr=subprocess.STDOUT,
                                    env={**os.environ, "PYTHONUNBUFFERED": "1"})

    def start_learner(self, resume: bool) -> None:
        args = ["learner", "--config", str(self.config), "--buffer", str(self.buffer_path),
                "--logdir", str(self.logdir)]
        self.learner = self._spawn("learner", *args, *(["--resume"] if resume else []))
        self.outcome.learner_starts += 1

    def start_actor(self, actor_id: int) -> None:
        self.actors[actor_id] = self._spawn(f"actor_{actor_id}", "actor", "--buffer",
                                            str(self.buffer_path), "--id", str(actor_id))
        self.outcome.actor_starts += 1

    def env_steps(self) -> int:
        try:
            return int(json.loads(progress_path(self.logdir).read_text())["env_steps"])
        except (OSError, ValueError, KeyError):
            return 0

    def _tail(self, name: str) -> str:
        return (self.logs / f"{name}.log").read_text(errors="replace")[-3000:]

    # ------------------------------------------------------------------ events
    def _plant(self, path: Path, make: Any) -> None:
        with contextlib.suppress(OSError):  # the disk may be full: then nothing is planted
            make(path)
            self.strays.add(os.lstat(path).st_ino)

    def _ahead(self, actor_id: int) -> Path:
        seq = self.buffer.next_seq(actor_id) + int(self.rng.integers(1, 8))  # reached in a run
        return self.buffer.episode_path(actor_id, seq)

    def play(self, event: str) -> None:
        self.outcome.events[event] += 1
        actor_id = int(self.rng.integers(0, 2))
        folder = self.buffer.actor_dir(actor_id)
        if event == "kill_actor" or event == "garbage_state":
            if event == "garbage_state":
                with contextlib.suppress(OSError):
                    (folder / "state.json").write_bytes(b"\xff{garbage")
            self.kill_actor(actor_id)
        elif event == "garbage_ledger":
            with contextlib.suppress(OSError):
                self.buffer.ledger_path.write_text("[not a ledger")
            self.kill_actor(actor_id)
        elif event == "kill_learner":
            assert self.learner is not None
            if self.learner.poll() is None and not self.learner_waits_for_space:
                self.learner.send_signal(signal.SIGKILL)
                self.learner.wait()
                self.start_learner(resume=True)
        elif event == "stray_ahead":
            self._plant(self._ahead(actor_id), lambda p: p.write_bytes(os.urandom(300)))
        elif event == "truncated_copy":
            real = [p for p in self.root.joinpath("buffer", "witness").iterdir()
                    if p.stat().st_ino not in self.strays][:1]
            if real:
                data = real[0].read_bytes()
                self._plant(self._ahead(actor_id), lambda p: p.write_bytes(data[: len(data) // 2]))
        elif event == "fifo":
            self._plant(self._ahead(actor_id), os.mkfifo)
        elif event == "symlink_fifo":
            self._plant(self._ahead(actor_id), lambda p: p.symlink_to(self.outside / "fifo"))
        elif event == "symlink_outside":
            self._plant(self._ahead(actor_id),
                        lambda p: p.symlink_to(self.outside / "precious.txt"))
        elif event == "folder":
            self._plant(self._ahead(actor_id), lambda p: p.mkdir())
        elif event == "fill_disk":
            self.fill()

    def kill_actor(self, actor_id: int) -> None:
        proc = self.actors[actor_id]
        if proc.poll() is None:
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            self.killed.add(proc.pid)
        self.restart_at[actor_id] = time.monotonic() + float(self.rng.uniform(0.0, 1.5))

    def fill(self) -> None:
        self.ballast = self.buffer_path / "ballast"
        # an already full disk may refuse the ballast file itself: that is full enough
        with contextlib.suppress(OSError), self.ballast.open("wb") as handle:
            while True:
                handle.write(b"\0" * (1 << 16))
                handle.flush()
        self.free_at = time.monotonic() + float(self.rng.uniform(1.0, 4.0))

    # ------------------------------------------------------------------ the run
    def run(self) -> Outcome:
        started = time.monotonic()
        witness = self.witness = Witness(self.buffer_path)
        witness.start()
        # every schedule kills both kinds of process and fills the disk once; the rest is drawn
        core = ["kill_actor", "kill_learner", *(["fill_disk"] if self.fill_possible else [])]
        drawn = self.rng.choice([e for e in EVENTS if e != "fill_disk" or self.fill_possible],
                                size=8 - len(core))
        events = [str(e) for e in self.rng.permutation([*core, *drawn])]
        triggers = sorted(int(s) for s in self.rng.integers(50, int(0.9 * MAX_STEPS), size=8))
        schedule = list(zip(triggers, events, strict=True))
        self.start_learner(resume=False)
        for actor_id in (0, 1):
            self.start_actor(actor_id)
        try:
            self._loop(schedule, started)
            deadline = time.monotonic() + EXIT_TIMEOUT_S
            for proc in self.actors.values():
                proc.wait(timeout=max(deadline - time.monotonic(), 1.0))
        finally:
            witness.done.set()
            witness.join(timeout=10)
            for proc in (self.learner, *self.actors.values()):
                if proc is not None and proc.poll() is None:
                    proc.kill()
                    proc.wait()
        self._check_actors_exited_cleanly()
        self.account(witness)
        self.outcome.seconds = time.monotonic() - started
        return self.outcome

    def _loop(self, schedule: list[tuple[int, str]], started: float) -> None:
        assert self.learner is not None
        progress, progressed_at = (-1, -1, -1), time.monotonic()
        while True:
            logged = sum(p.stat().st_size for p in self.logs.iterdir())
            now = (self.env_steps(), len(self.witness.seen), logged)
            if now != progress:
                progress, progressed_at = now, time.monotonic()
            if time.monotonic() - progressed_at > STALL_S or \
                    time.monotonic() - started > RUN_TIMEOUT_S:
                pytest.fail(f"seed {self.seed}: hung at {now[0]} steps, {now[1]} episodes:\n"
                            f"{self._tail('learner')}")
            if self.ballast is not None and time.monotonic() >= self.free_at:
                self.ballast.unlink(missing_ok=True)
                self.ballast = None
            code = self.learner.poll()
            if code == 0:
                for actor_id in list(self.restart_at):  # they see stop.json and exit
                    del self.restart_at[actor_id]
                    self.start_actor(actor_id)
                return
            if code is not None and not self.learner_waits_for_space:
                log = (self.logs / "learner.log").read_text(errors="replace")
                last = log.strip().splitlines()[-1] if log.strip() else ""
                assert any(text in last for text in FULL_DISK_LINES), \
                    f"seed {self.seed}: learner exited {code}:\n{log[-3000:]}"
                self.outcome.disk_full_exits += 1
                self.learner_waits_for_space = True
            if self.learner_waits_for_space and self.ballast is None:  # space is back: resume
                self.learner_waits_for_space = False
                self.start_learner(resume=True)
            for actor_id, proc in self.actors.items():
                code = proc.poll()
                if code is not None and code != 0 and proc.pid not in self.killed:
                    pytest.fail(f"seed {self.seed}: actor {actor_id} exited {code}:\n"
                                f"{self._tail(f'actor_{actor_id}')}")
                if actor_id in self.restart_at and time.monotonic() >= self.restart_at[actor_id]:
                    del self.restart_at[actor_id]
                    self.start_actor(actor_id)
            if schedule and self.ballast is None and self.env_steps() >= schedule[0][0]:
                self.play(schedule.pop(0)[1])
            time.sleep(0.05)

    def _check_actors_exited_cleanly(self) -> None:
        for name in ("learner", "actor_0", "actor_1"):
            log = (self.logs / f"{name}.log").read_text(errors="replace")
            assert "Traceback" not in log, f"seed {self.seed}: {name}:\n{log[-3000:]}"
        for actor_id, proc in self.actors.items():
            assert proc.returncode == 0, (f"seed {self.seed}: actor {actor_id}: "
                                          f"{self._tail(f'actor_{actor_id}')}")

    # ------------------------------------------------------------------ accounting
    def account(self, witness: Witness) -> None:
        run_id = self.buffer.run_id()
        assert run_id is not None
        spec = EpisodeSpec(run_id, 1, 724)
        real: Counter[str] = Counter()
        for path in witness.folder.iterdir():
            if path.stat().st_ino in self.strays:
                continue
            episode = read_episode(path, spec)  # a real episode must never be damaged
            real[_hash(episode.observations, episode.actions, episode.rewards)] += 1
        assert max(real.values()) == 1  # every real episode is distinct content

        latest = ckpt.latest_checkpoint(self.logdir)
        assert latest is not None
        import safetensors.numpy

        state = safetensors.numpy.load_file(str(latest / "replay.safetensors"))
        meta = state["meta_int"]
        assert meta[2] < meta[0], "the replay buffer wrapped: it cannot witness every episode"
        ends = np.flatnonzero(state["steps_left"] == 0)
        replay: Counter[str] = Counter()
        begin = 0
        for end in ends:
            replay[_hash(state["observations"][begin:end + 1], state["actions"][begin:end],
                         state["rewards"][begin:end])] += 1
            begin = end + 1
        pending: Counter[str] = Counter()
        for actor_id in self.buffer.actor_ids():
            for _, path in self.buffer.pending(actor_id) + self.buffer.ingested(actor_id):
                if stat.S_ISREG(os.lstat(path).st_mode) and os.lstat(path).st_ino not in \
                        self.strays:
                    episode = read_episode(path, spec)
                    pending[_hash(episode.observations, episode.actions,
                                  episode.rewards)] += 1

        assert max(replay.values()) == 1, f"seed {self.seed}: an episode was ingested twice"
        assert not set(replay) & set(pending), f"seed {self.seed}: ingested and still pending"
        assert replay + pending == real, (
            f"seed {self.seed}: {len(real - replay - pending)} real episodes lost, "
            f"{len(replay + pending - real)} unknown ones ingested")
        assert (self.outside / "precious.txt").read_text() == "never moved"
        assert stat.S_ISFIFO(os.lstat(self.outside / "fifo").st_mode)
        self.outcome.episodes = sum(real.values())
        self.outcome.in_replay = sum(replay.values())
        self.outcome.pending = sum(pending.values())
        quarantine = self.buffer.quarantine_dir
        self.outcome.quarantined = sum(1 for p in quarantine.iterdir()
                                       if not p.name.endswith(".reason.json")) \
            if quarantine.is_dir() else 0


@contextlib.contextmanager
def _tmpfs(path: Path, size: str = "24m") -> Any:
    path.mkdir()
    mounted = os.geteuid() == 0 and subprocess.run(
        ["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(path)],
        capture_output=True, check=False).returncode == 0
    try:
        yield mounted
    finally:
        if mounted:
            subprocess.run(["umount", "-l", str(path)], check=False)


def run_schedule(root: Path, world: Path, seed: int) -> Outcome:
    """One schedule in ``root`` (a tmpfs for the buffer where one can be mounted)."""
    root.mkdir(parents=True)
    with _tmpfs(root / "buffer") as mounted:
        chaos = Chaos(root, root / "buffer", world, seed)
        chaos.fill_possible = mounted
        return chaos.run()


def _report(outcomes: list[Outcome]) -> str:
    lines = ["| seed | events | episodes | in replay | pending | quarantined | learner starts "
             "| actor starts | disk-full exits | s |", "|" + "---|" * 10]
    for o in outcomes:
        events = ", ".join(f"{k} {v}" for k, v in sorted(o.events.items()))
        lines.append(f"| {o.seed} | {events} | {o.episodes} | {o.in_replay} | {o.pending} | "
                     f"{o.quarantined} | {o.learner_starts} | {o.actor_starts} | "
                     f"{o.disk_full_exits} | {o.seconds:.0f} |")
    return "\n".join(lines)


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
@pytest.mark.timeout(1800)
@pytest.mark.parametrize("seed", [0, 1])
def test_chaos_schedule_loses_nothing_and_nothing_hangs(tmp_path: Path, arena_world: Path,
                                                        seed: int) -> None:
    outcome = run_schedule(tmp_path / "chaos", arena_world, seed)
    print(_report([outcome]))
    assert outcome.in_replay > 0


@pytest.mark.long  # deselected by default (pyproject addopts): pytest -m long runs it
@pytest.mark.timeout(4 * 3600)
def test_chaos_twenty_schedules(tmp_path: Path, arena_world: Path) -> None:
    first, last = (int(v) for v in os.environ.get("ROS_JACKAL_EXT_CHAOS_SEEDS",
                                                  "100-119").split("-"))  # split across runs
    outcomes = [run_schedule(tmp_path / f"chaos_{seed}", arena_world, seed)
                for seed in range(first, last + 1)]
    table = _report(outcomes)
    out = os.environ.get("ROS_JACKAL_EXT_CHAOS_TABLE")
    if out:
        Path(out).write_text(table + "\n")
    print(table)
