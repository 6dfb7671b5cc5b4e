"""``ros_jackal_ext train``: one learner and N actor processes on this machine, supervised.

The children are ordinary ``ros_jackal_ext learner`` / ``actor`` processes (the same ones a
cluster would run), talking only through the buffer directory. They run in their own sessions,
so a terminal's Ctrl-C reaches the supervisor alone; it then sends SIGTERM to every child (the
learner writes a checkpoint, actors drop their unfinished episode) and SIGKILLs an actor still
there after ``ACTOR_STOP_GRACE_S`` (a hung one must not hold the stop up) and the learner after
``LEARNER_STOP_GRACE_S``, or at once on a second Ctrl-C. On Linux each child also gets
PR_SET_PDEATHSIG, so even a ``kill -9`` of the supervisor leaves no orphans: the learner gets
SIGTERM (its checkpoint), an actor SIGKILL (it loses at most an unfinished episode, and no long
reset delays it). The supervisor holds the buffer's owner lock (``training.locks``); the learner
shares it through an inherited descriptor, actors never do.

A crashed actor is restarted and reported; one that crashes the same way
``MAX_IDENTICAL_CRASHES`` times in a row without writing an episode ends the run with that error
(a bad config or world would otherwise be retried forever). An actor that exits cleanly while no
stop.json is in force (it saw the previous finish's) is restarted too. If the learner exits, the
run is over. Child output goes to ``LOGDIR/logs/{learner,actor_<K>}.log``.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TextIO

from tqdm import tqdm

from ros_jackal_ext.processes import parent_death_signal
from ros_jackal_ext.training.buffer_dir import BufferDir, storage_errors
from ros_jackal_ext.training.learner import progress_path

__all__ = ["Supervisor"]

LEARNER_STOP_GRACE_S = 120.0
"""How long the learner may take to write its final checkpoint after SIGTERM."""
ACTOR_STOP_GRACE_S = 3.0
"""How long an actor may take to stop after SIGTERM (it only drops its unfinished episode)."""
KILL_WAIT_S = 5.0
"""How long to wait for a SIGKILLed child to be gone (one stuck in the kernel is reported)."""
MAX_IDENTICAL_CRASHES = 5
"""Consecutive crashes of one actor with the same exit code and last log line, with no episode
written in between, after which the supervisor gives up on the run."""


class Supervisor:
    """Starts, watches and stops the learner and actor processes of one local run."""

    def __init__(self, learner_args: Sequence[str], buffer: Path, logdir: Path, num_actors: int,
                 *, out: TextIO = sys.stderr, restart_delay_s: float = 1.0,
                 learner_fds: Sequence[int] = ()):
        """``learner_fds``: descriptors the learner inherits (the owner lock), no actor does."""
        self.learner_args = list(learner_args)
        self.learner_fds = tuple(learner_fds)
        self.buffer = buffer
        self.logdir = logdir
        self.num_actors = num_actors
        self.out = out
        self.restart_delay_s = restart_delay_s
        self.log_dir = logdir / "logs"
        self.learner: subprocess.Popen[bytes] | None = None
        self.actors: dict[int, subprocess.Popen[bytes]] = {}
        self.restarts: dict[int, int] = {}
        self.stopping = False
        self.hurry = False  # a second signal: kill what is left now
        self.gave_up: str | None = None
        self._crashes: dict[int, tuple[str, int]] = {}  # actor -> (signature, times in a row)
        self._started_at: dict[int, int] = {}  # actor -> its next episode number at spawn
        self._finished: set[int] = set()

    def _spawn(self, args: Sequence[str], log_name: str, *, death_signal: int,
               pass_fds: Sequence[int] = ()) -> subprocess.Popen[bytes]:
        with storage_errors(self.log_dir):  # a read-only or full logdir: one line, no traceback
            self.log_dir.mkdir(parents=True, exist_ok=True)
            log_file = (self.log_dir / log_name).open("ab")
        with log_file:
            return subprocess.Popen([sys.executable, "-m", "ros_jackal_ext.cli", *args],
                                    stdout=log_file, stderr=subprocess.STDOUT,
                                    start_new_session=True, pass_fds=pass_fds,
                                    preexec_fn=parent_death_signal(death_signal))

    def _spawn_actor(self, actor_id: int) -> None:
        self._started_at[actor_id] = self._next_seq(actor_id)
        self.actors[actor_id] = self._spawn(
            ["actor", "--buffer", str(self.buffer), "--id", str(actor_id)],
            f"actor_{actor_id}.log", death_signal=signal.SIGKILL)

    def run(self, progress: Any = None) -> int:
        """Supervise until the learner exits or a signal arrives; returns the learner's code."""
        previous = {sig: signal.signal(sig, self._on_signal)
                    for sig in (signal.SIGINT, signal.SIGTERM)}
        try:
            self.learner = self._spawn(["learner", *self.learner_args], "learner.log",
                                       death_signal=signal.SIGTERM, pass_fds=self.learner_fds)
            for actor_id in range(self.num_actors):
                self._spawn_actor(actor_id)
            while not self.stopping:
                code = self.learner.poll()
                if code is not None:
                    return self._learner_exited(code)
                self._watch_actors()
                if self.gave_up is not None:
                    self._report(self.gave_up)
                    self._shutdown()
                    return 1
                if progress is not None:
                    progress(self.read_progress())
                time.sleep(0.5)
            return self._shutdown()
        finally:
            self._shutdown()
            for sig, handler in previous.items():
                signal.signal(sig, handler)

    def _on_signal(self, signum: int, frame: Any) -> None:
        self.hurry = self.stopping
        self.stopping = True

    def _watch_actors(self) -> None:
        for actor_id, proc in list(self.actors.items()):
            code = proc.poll()
            if code is None or actor_id in self._finished:
                continue
            if code == 0:  # the learner's stop.json: nothing to restart, unless it was stale
                if self._stop_in_force():
                    self._finished.add(actor_id)
                    continue
                self._report(f"actor {actor_id} exited cleanly but the run is not finished "
                             "(a stale stop.json?); restarting it")
                time.sleep(self.restart_delay_s)
                self._spawn_actor(actor_id)
                continue
            if self._same_crash_again(actor_id, code):
                return
            self.restarts[actor_id] = self.restarts.get(actor_id, 0) + 1
            self._report(f"actor {actor_id} exited with code {code}; restarting "
                         f"(restart {self.restarts[actor_id]}, log "
                         f"{self.log_dir / f'actor_{actor_id}.log'})")
            time.sleep(self.restart_delay_s)
            self._spawn_actor(actor_id)

    def _same_crash_again(self, actor_id: int, code: int) -> bool:
        """Count identical crashes in a row; True (and ``gave_up`` set) at the limit."""
        log_path = self.log_dir / f"actor_{actor_id}.log"
        last = next((line for line in reversed(_tail(log_path, 5).splitlines()) if line.strip()),
                    "(no output)")
        signature = f"code {code}: {last.strip()}"
        previous, times = self._crashes.get(actor_id, ("", 0))
        progressed = self._next_seq(actor_id) > self._started_at.get(actor_id, 0)
        times = times + 1 if signature == previous and not progressed else 1
        self._crashes[actor_id] = (signature, times)
        if times >= MAX_IDENTICAL_CRASHES:
            self.gave_up = (f"error: actor {actor_id} crashed {times} times in a row the same way "
                            f"({signature}); giving up (log {log_path})")
        return self.gave_up is not None

    def _stop_in_force(self) -> bool:
        return BufferDir(self.buffer).stop_requested()

    def _next_seq(self, actor_id: int) -> int:
        try:
            return BufferDir(self.buffer).next_seq(actor_id)
        except Exception:  # progress is a hint: never let it stop the supervision
            return 0

    def _learner_exited(self, code: int) -> int:
        if code != 0:
            tail = _tail(self.log_dir / "learner.log")
            self._report(f"learner exited with code {code}; last lines of its log:\n{tail}")
        self._shutdown()
        return code

    def _shutdown(self) -> int:
        """SIGTERM every child, SIGKILL stragglers after their grace; the learner's exit code.

        Actors and the learner stop in parallel; every wait has a deadline.
        """
        actors = list(self.actors.values())
        for proc in (self.learner, *actors):
            if proc is not None and proc.poll() is None:
                proc.send_signal(signal.SIGTERM)
        self._stop_within(actors, ACTOR_STOP_GRACE_S)
        if self.learner is not None:
            self._stop_within([self.learner], LEARNER_STOP_GRACE_S)
        code = self.learner.returncode if self.learner is not None else 0
        return 130 if self.stopping and code in (0, None) else int(code or 0)

    def _stop_within(self, procs: Sequence[subprocess.Popen[bytes]], grace_s: float) -> None:
        """Wait up to ``grace_s`` (less after a second signal) for ``procs``, then SIGKILL them."""
        deadline = time.monotonic() + grace_s
        while (any(p.poll() is None for p in procs) and time.monotonic() < deadline
               and not self.hurry):
            time.sleep(0.05)
        for proc in procs:
            if proc.poll() is not None:
                continue
            proc.kill()
            try:
                proc.wait(timeout=KILL_WAIT_S)
            except subprocess.TimeoutExpired:
                self._report(f"pid {proc.pid} did not exit {KILL_WAIT_S:g} s after SIGKILL "
                             "(stuck in the kernel?); leaving it")

    def read_progress(self) -> dict[str, Any] | None:
        """The learner's latest progress.json, or None before its first write."""
        try:
            progress: dict[str, Any] = json.loads(
                progress_path(self.logdir).read_text(encoding="utf-8"))
        except (FileNotFoundError, ValueError):
            return None
        return progress

    def _report(self, message: str) -> None:
        tqdm.write(f"ros_jackal_ext train: {message}", file=self.out)


def _tail(path: Path, lines: int = 15) -> str:
    try:
        return "\n".join(path.read_text(encoding="utf-8", errors="replace").splitlines()[-lines:])
    except FileNotFoundError:
        return "(no log)"
