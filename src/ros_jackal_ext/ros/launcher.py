"""A private roscore + lock-step sim node for the ROS backend: ``roslaunch -p <free port>``.

The launch runs in the sourced catkin workspace (so ``ros_jackal_ext`` resolves even when the
caller's shell is not sourced), in its own session, with its output in a temporary file (a pipe
nobody drains would block roslaunch once full). It gets SIGTERM if this process dies first
(``PR_SET_PDEATHSIG``); roslaunch then stops rosmaster and the node, so nothing is orphaned.
"""

from __future__ import annotations

import atexit
import os
import shlex
import signal
import socket
import subprocess
import tempfile
from pathlib import Path
from typing import Any

import rosgraph

from ros_jackal_ext import ros_names
from ros_jackal_ext.paths import package_root
from ros_jackal_ext.processes import die_with_parent

__all__ = ["SimLaunch", "master_up", "serves_sim"]


class SimLaunch:
    """``roslaunch ros_jackal_ext sim.launch realtime:=false``, started now.

    Args:
        world: the world file.
        lockstep_period: the node's ``~lockstep_period`` (s).
        port: the master's port (roslaunch starts a master there unless one runs); None picks a
            free one.
        plugins: the node's ``~plugins`` folder ('' for none).
    """

    def __init__(self, world: Path, lockstep_period: float, port: int | None = None,
                 plugins: str = "") -> None:
        if port is None:
            with socket.socket() as sock:
                sock.bind(("localhost", 0))
                port = sock.getsockname()[1]
        self.uri = f"http://localhost:{port}"
        setup = package_root() / "catkin_ws/devel/setup.bash"
        launch = (f"roslaunch -p {port} ros_jackal_ext sim.launch world:={shlex.quote(str(world))} "
                  f"realtime:=false lockstep_period:={lockstep_period}")
        if plugins:
            launch += f" plugins:={shlex.quote(str(Path(plugins).resolve()))}"
        command = f"source {setup} && exec {launch}" if setup.is_file() else f"exec {launch}"
        env = {**os.environ, "ROS_MASTER_URI": self.uri,
               "PATH": f"/usr/bin:{os.environ.get('PATH', '')}"}
        # lives as long as the launch: stop() closes it, exit_report() reads it
        self._log = tempfile.TemporaryFile()  # noqa: SIM115
        self._proc = subprocess.Popen(["bash", "-c", command], env=env, start_new_session=True,
                                      stdout=self._log, stderr=subprocess.STDOUT,
                                      preexec_fn=die_with_parent)
        atexit.register(self.stop)

    @property
    def pid(self) -> int:
        """Roslaunch's pid (bash execs it)."""
        return self._proc.pid

    @property
    def alive(self) -> bool:
        """Whether roslaunch is still running."""
        return self._proc.poll() is None

    def exit_report(self) -> str:
        """How roslaunch ended, with the tail of its output ('' while it runs)."""
        if self.alive:
            return ""
        self._log.seek(0)
        tail = self._log.read().decode(errors="replace")[-800:].strip()
        return f"roslaunch exited with {self._proc.returncode}: ...{tail}"

    def stop(self) -> None:
        """SIGINT (roslaunch stops its nodes and master), SIGKILL after 15 s; idempotent."""
        if self.alive:
            os.killpg(self._proc.pid, signal.SIGINT)
            try:
                self._proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(self._proc.pid, signal.SIGKILL)
                self._proc.wait()
        if not self._log.closed:
            self._log.close()
        atexit.unregister(self.stop)


def _system_state(uri: str) -> Any:
    if not uri:
        return None
    try:
        return rosgraph.Master("/ros_backend_probe", master_uri=uri).getSystemState()
    except Exception:  # no master there (connection refused, bad URI)
        return None


def master_up(uri: str) -> bool:
    """A ROS master answers at ``uri``."""
    return _system_state(uri) is not None


def serves_sim(uri: str) -> bool:
    """A master answers at ``uri`` and someone there serves /gazebo/unpause_physics."""
    state = _system_state(uri)
    return state is not None and any(name == ros_names.UNPAUSE_PHYSICS for name, _ in state[2])
