"""Helpers of the integration tests: free ports, processes in a sourced workspace, /proc checks."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import threading
import time
from collections.abc import Callable
from pathlib import Path

from ros_jackal_ext.paths import package_root

REPO = package_root()
DEVEL_SETUP = REPO / "catkin_ws/devel/setup.bash"


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("localhost", 0))
        return int(sock.getsockname()[1])


def ros_env(uri: str) -> dict[str, str]:
    return {**os.environ, "ROS_MASTER_URI": uri, "PATH": f"/usr/bin:{os.environ['PATH']}",
            "ROS_HOME": os.environ.get("ROS_HOME", "/tmp/ros_jackal_ext_test_ros")}


def start(command: str, uri: str) -> subprocess.Popen[bytes]:
    """``command`` in a sourced workspace, in its own session; its logs go to $ROS_HOME/log."""
    return subprocess.Popen(["bash", "-c", f"source {DEVEL_SETUP} && exec {command}"],
                            env=ros_env(uri), start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def stop(proc: subprocess.Popen[bytes]) -> None:
    """SIGINT (roslaunch stops its nodes), then SIGKILL; assert none of its processes is left."""
    procs = [proc.pid, *descendants(proc.pid)]
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert wait_until(lambda: not alive(procs), 10.0), alive(procs)


def wait_until(predicate: Callable[[], bool], timeout: float) -> bool:
    """Poll ``predicate`` every 50 ms until true or ``timeout`` wall seconds (not a timing test)."""
    end = time.monotonic() + timeout
    tick = threading.Event()
    while not predicate():
        if time.monotonic() > end:
            return False
        tick.wait(0.05)
    return True




def wait_for_service(name: str, timeout: float = 60.0) -> None:
    import rospy

    rospy.wait_for_service(name, timeout=timeout)


def service_pid(name: str) -> int | None:
    """The pid of the node the master names as ``name``'s provider now (None: none or gone)."""
    import xmlrpc.client

    import rosgraph

    master = rosgraph.Master("/rosutil")
    try:
        _, _, services = master.getSystemState()
        nodes = next((providers for service, providers in services if service == name), [])
        if not nodes:
            return None
        api = xmlrpc.client.ServerProxy(master.lookupNode(nodes[0]))
        code, _, pid = api.getPid("/rosutil")
    except (OSError, rosgraph.MasterError, xmlrpc.client.Error):
        return None
    return int(pid) if code == 1 else None


def descendants(pid: int) -> list[int]:
    """All live descendants of ``pid``, from /proc (roslaunch puts each node in its own session,
    so process groups do not find them)."""
    children: dict[int, list[int]] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if fields[0] != "Z":
            children.setdefault(int(fields[1]), []).append(int(stat.parent.name))
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def alive(pids: list[int]) -> list[int]:
    """The pids in ``pids`` that still run (zombies count as gone)."""
    live = []
    for pid in pids:
        try:
            state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if state != "Z":
            live.append(pid)
    return live
