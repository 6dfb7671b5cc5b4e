"""A BARN Challenge client of our own: what the challenge's ``run.py`` does, against our stack.

Written for this project from the protocol (Daffan/the-barn-challenge's run.py, gazebo_simulation.py
and report_test.py; docs/barn_challenge.md), none of its code:

1. ``roslaunch jackal_helper/launch/gazebo_launch.launch world_name:=W gui:=false`` (ours starts the
   sim node at real_time_factor 10), then ``/gazebo/set_model_state`` puts model ``jackal`` at
   (-2.25, 3, yaw 1.57) in ``world`` until ``/gazebo/get_model_state`` finds it within 0.1 m and no
   ``/collision`` true arrived since the previous check;
2. ``roslaunch jackal_helper/launch/move_base_DWA.launch`` (ours: nav.launch barn+dwa recovery),
   one ``MoveBaseGoal`` (0, 10) in ``odom`` through actionlib ``/move_base``;
3. the clock starts at the first poll that finds the robot 0.1 m from the start; then every 0.1 s
   of sim time: the ground truth from get_model_state and any ``/collision`` true since the last
   poll; the run ends collided, at 100 s (timeout) or within 1 m of (-2.25, 13) (succeeded), that
   order of precedence;
4. t_opt = the reference path's length / 2 m/s (cells x = c * 0.15 - 0.075 - 4.5,
   y = r * 0.15 + 0.075 + 5, start prepended, goal appended); metric = success * t_opt /
   clip(t, k t_opt, 8 t_opt): k = 2 (run.py since 2024-02), k = 4 (before: ``metric_4x``).

Run as a script (in a shell that sourced catkin_ws/devel/setup.bash, with a master running) it
prints one JSON line and appends run.py's result line to ``--out``; one world per process, as
run.py (each run starts a new sim node, whose clock starts at 0)::

    python test/integration/barn_harness.py --worlds DIR --world_idx 0 --out out.txt

``--as-run-py`` adds run.py's fixed waits (5 s after the Gazebo launch, 1 s after each teleport)
for a wall time comparable with run.py's; by default every wait is a deadline on a condition.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import subprocess
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from rosutil import REPO, start, stop

HELPER = REPO / "barn_challenge" / "jackal_helper"
INIT = (-2.25, 3.0, 1.57)
GOAL_OFFSET = (0.0, 10.0)
GOAL = (INIT[0] + GOAL_OFFSET[0], INIT[1] + GOAL_OFFSET[1])
MOVED_M = 0.1
SUCCESS_M = 1.0
LIMIT_S = 100.0
POLL_S = 0.1
STARTUP_S = 60.0
"""Wall-clock deadline of every start-up wait (services, the teleport, the action server)."""


@dataclass(frozen=True)
class HarnessRun:
    """One run: run.py's result fields, both metrics, and the wall time it took."""

    world_idx: int
    status: str
    time: float
    metric: float
    metric_4x: float
    wall_s: float
    """From the first roslaunch to both launches stopped."""
    startup_s: float
    """From the first roslaunch to the goal sent."""
    drive_s: float
    """From the goal sent to the run's end (then both launches are stopped)."""
    final: tuple[float, float]
    """The ground truth at the run's end (world frame)."""

    @property
    def success(self) -> bool:
        return self.status == "succeeded"

    def run_py_line(self) -> str:
        """The line run.py appends to its --out file."""
        return (f"{self.world_idx} {int(self.success)} {int(self.status == 'collided')} "
                f"{int(self.status == 'timeout')} {self.time:.4f} {self.metric:.4f}\n")


def optimal_time(path_file: Path) -> float:
    """t_opt (s): the reference path in metres, start to goal, at 2 m/s."""
    cells = np.load(path_file, allow_pickle=False).astype(float)
    points = [INIT[:2], *((c * 0.15 - 0.075 - 4.5, r * 0.15 + 0.075 + 5.0) for c, r in cells),
              GOAL]
    return sum(math.dist(a, b) for a, b in itertools.pairwise(points)) / 2.0


def nav_metric(success: bool, t: float, t_opt: float, lower: float) -> float:
    """success * t_opt / clip(t, lower * t_opt, 8 t_opt)."""
    return float(success) * t_opt / float(np.clip(t, lower * t_opt, 8.0 * t_opt))


class Client:
    """The ROS side of the harness: teleport, ground truth, /collision, the move_base goal."""

    def __init__(self) -> None:
        import rospy
        from gazebo_msgs.srv import GetModelState, SetModelState
        from std_msgs.msg import Bool

        self.rospy = rospy
        for name in ("/gazebo/set_model_state", "/gazebo/get_model_state"):
            rospy.wait_for_service(name, timeout=STARTUP_S)
        self._set = rospy.ServiceProxy("/gazebo/set_model_state", SetModelState)
        self._get = rospy.ServiceProxy("/gazebo/get_model_state", GetModelState)
        self._hits = 0
        rospy.Subscriber("/collision", Bool, self._on_collision)

    def _on_collision(self, msg: object) -> None:
        self._hits += bool(msg.data)  # type: ignore[attr-defined]

    def collided(self) -> bool:
        """Any /collision true since the previous call."""
        hits, self._hits = self._hits, 0
        return hits > 0

    def position(self) -> tuple[float, float]:
        """The ground truth of model ``jackal`` in ``world``."""
        pose = self._get("jackal", "world").pose.position
        return pose.x, pose.y

    def teleport(self) -> None:
        from gazebo_msgs.msg import ModelState

        state = ModelState(model_name="jackal", reference_frame="world")
        state.pose.position.x, state.pose.position.y = INIT[0], INIT[1]
        state.pose.orientation.z = math.sin(INIT[2] / 2.0)
        state.pose.orientation.w = math.cos(INIT[2] / 2.0)
        self._set(state)

    def send_goal(self) -> object:
        import actionlib
        from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

        action = actionlib.SimpleActionClient("/move_base", MoveBaseAction)
        deadline = time.monotonic() + STARTUP_S  # a wall deadline: the sim clock runs 10x
        while not action.wait_for_server(self.rospy.Duration(0.5)):
            if time.monotonic() > deadline:
                msg = f"no /move_base action server within {STARTUP_S} s"
                raise TimeoutError(msg)
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "odom"
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = GOAL_OFFSET
        goal.target_pose.pose.orientation.w = 1.0
        action.send_goal(goal)
        return action

    def now(self) -> float:
        return float(self.rospy.get_time())

    def wait_sim(self, seconds: float, since: float) -> None:
        """Until ``seconds`` of sim time after ``since`` (a wall deadline: a stopped clock)."""
        deadline = time.monotonic() + STARTUP_S
        while self.now() - since < seconds:
            if time.monotonic() > deadline:
                msg = "the sim clock stopped"
                raise TimeoutError(msg)
            time.sleep(0.005)


def _wait_for_sim_time(uri: str) -> None:
    """Until the launch has set /use_sim_time, so that init_node takes sim time as run.py's."""
    import rosgraph

    master, deadline = rosgraph.Master("/barn_harness_probe", master_uri=uri), time.monotonic()
    while True:
        try:
            if master.hasParam("/use_sim_time") and master.getParam("/use_sim_time"):
                return
        except (OSError, rosgraph.MasterError):
            pass
        if time.monotonic() - deadline > STARTUP_S:
            msg = "no /use_sim_time from gazebo_launch.launch"
            raise TimeoutError(msg)
        time.sleep(0.05)


def _roslaunch(launch_file: str, uri: str, **args: str) -> subprocess.Popen[bytes]:
    """``roslaunch FILE args`` with our jackal_helper first on ROS_PACKAGE_PATH (as rospack finds
    it for run.py)."""
    line = " ".join(f"{k}:={v}" for k, v in args.items())
    return start(f"env ROS_PACKAGE_PATH={HELPER.parent}:$ROS_PACKAGE_PATH roslaunch "
                 f"{HELPER / 'launch' / launch_file} {line}", uri)


def run_world(idx: int, worlds: Path, *, as_run_py: bool = False, rtf: float = 10.0
              ) -> HarnessRun:
    """One run of world ``idx`` of ``worlds`` (``world_<i>.world``, ``path_files/path_<i>.npy``)."""
    uri = os.environ["ROS_MASTER_URI"]
    t_opt = optimal_time(worlds / "path_files" / f"path_{idx}.npy")
    wall0 = time.monotonic()
    launches = [_roslaunch("gazebo_launch.launch", uri, world_name=str(worlds /
                                                                       f"world_{idx}.world"),
                           gui="false", real_time_factor=str(rtf))]
    try:
        if as_run_py:
            time.sleep(5.0)
        _wait_for_sim_time(uri)
        import rospy

        rospy.init_node("barn_harness", anonymous=True, disable_signals=True)
        client = Client()
        deadline = time.monotonic() + STARTUP_S
        while True:  # teleport until there and clear of obstacles, as run.py's reset loop
            client.teleport()
            client.wait_sim(0.5, client.now())  # /collision messages of the new pose arrive
            if as_run_py:
                time.sleep(1.0)
            if math.dist(client.position(), INIT[:2]) <= MOVED_M and not client.collided():
                break
            if time.monotonic() > deadline:
                msg = "the teleport to the start did not hold"
                raise TimeoutError(msg)
        launches.append(_roslaunch("move_base_DWA.launch", uri))
        client.send_goal()
        startup_s = time.monotonic() - wall0
        status, elapsed, final = _drive(client)
        drive_s = time.monotonic() - wall0 - startup_s
    finally:
        for proc in launches:
            stop(proc)
    return HarnessRun(idx, status, elapsed, nav_metric(status == "succeeded", elapsed, t_opt, 2.0),
                      nav_metric(status == "succeeded", elapsed, t_opt, 4.0),
                      time.monotonic() - wall0, startup_s, drive_s, final)


def _drive(client: Client) -> tuple[str, float, tuple[float, float]]:
    """run.py's steps 2-3: start the clock at the first motion, poll every 0.1 s of sim time.

    Returns the status, the time since the clock's start, and the last polled position.
    """
    t_goal = client.now()
    while True:  # the clock starts at the poll that finds the robot moved 0.1 m
        t = client.now()
        here = client.position()
        if math.dist(here, INIT[:2]) >= MOVED_M:
            break
        if t - t_goal >= LIMIT_S:  # never moved: run.py would wait for ever
            return "timeout", LIMIT_S, here
        time.sleep(0.01)
    t0, collided = t, False
    while math.dist(here, GOAL) > SUCCESS_M and not collided and t - t0 < LIMIT_S:
        t = client.now()
        here = client.position()
        collided = client.collided()
        client.wait_sim(POLL_S, t)
    if collided:
        return "collided", t - t0, here
    return ("timeout" if t - t0 >= LIMIT_S else "succeeded"), t - t0, here


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", type=Path, required=True,
                        help="BARN folder: world_<i>.world and path_files/path_<i>.npy")
    parser.add_argument("--world_idx", type=int, required=True)
    parser.add_argument("--out", type=Path, default=None, help="append run.py's result line")
    parser.add_argument("--as-run-py", action="store_true", help="run.py's fixed sleeps too")
    parser.add_argument("--real-time-factor", type=float, default=10.0,
                        help="gazebo_launch.launch's real_time_factor (run.py passes none: 10)")
    args = parser.parse_args(argv)
    run = run_world(args.world_idx, args.worlds.resolve(), as_run_py=args.as_run_py,
                    rtf=args.real_time_factor)
    print(json.dumps({**asdict(run), "success": run.success}), flush=True)
    if args.out is not None:
        with args.out.open("a") as out:
            out.write(run.run_py_line())
    return 0


if __name__ == "__main__":
    sys.exit(main())
