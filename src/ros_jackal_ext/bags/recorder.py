"""Write one ROS 1 bag per evaluation run with rosbags (no ROS master, no rospy).

Shaped like ``rosbags.rosbag1.Writer``: a context manager that refuses to overwrite. Like
``rosbag record`` it writes ``<name>.bag.active`` and renames it to ``<name>.bag`` when it closes
cleanly (after an fsync), so a reader never takes a half-written bag for a finished one; a run
that raises leaves the ``.active`` file, as an interrupted ``rosbag record`` does. Messages are
serialised with the ROS1_NOETIC typestore (tf2_msgs/TFMessage registered from its definition,
same md5sum as ROS's), so ``rosbag info`` and python3-rosbag read the bags. Each connection header
carries ROS's own full message text when the ROS message packages are importable (Debian's
python3-*-msgs): ``rosbag check`` compares that text, comments included, with the installed
definitions, and rosbags' regenerated text (comments stripped) would make it ask for a no-op
migration. Without ROS, rosbags' text is used (same md5sums; the bags still play).

Topics, as Gazebo + jackal_helper + move_base publish them (frames REP 105, stamps in sim time):

| topic                         | type                       | frame                     |
|-------------------------------|----------------------------|---------------------------|
| /front/scan                   | sensor_msgs/LaserScan      | front_laser               |
| /odometry/filtered            | nav_msgs/Odometry          | odom -> base_link         |
| /tf                           | tf2_msgs/TFMessage         | odom -> base_link         |
| /tf_static (latched)          | tf2_msgs/TFMessage         | base_link -> front_laser  |
| /cmd_vel                      | geometry_msgs/Twist        | base_link                 |
| /collision                    | std_msgs/Bool              |                           |
| /move_base_simple/goal        | geometry_msgs/PoseStamped  | odom                      |
| /move_base/NavfnROS/plan      | nav_msgs/Path              | odom                      |
| /gazebo/model_states          | gazebo_msgs/ModelStates    | world (= odom here)       |
| /collision_dynamic            | std_msgs/Bool              |                           |

The last two only in runs with moving obstacles (issue 15): the robot ("jackal") and every
obstacle present, as gazebo_ros publishes its models, and whether the latest contact was with a
moving obstacle (ours). ``gazebo_msgs/ModelStates`` is registered from its definition (same
md5sum as gazebo_msgs'), as TFMessage is.
"""

from __future__ import annotations

import importlib
import json
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from types import TracebackType
from typing import Any

import numpy as np
from rosbags.rosbag1 import Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from ros_jackal_ext import ros_names
from ros_jackal_ext.sim.geometry import ObstacleState, Pose2D
from ros_jackal_ext.sim.lidar import LidarConfig

__all__ = ["MODEL_STATES_MSG", "ROBOT_MODEL", "TOPICS", "BagRecorder", "stamp_ns", "typestore"]

TOPICS = {
    "scan": (ros_names.SCAN, "sensor_msgs/msg/LaserScan"),
    "odom": (ros_names.ODOM, "nav_msgs/msg/Odometry"),
    "tf": (ros_names.TF, "tf2_msgs/msg/TFMessage"),
    "tf_static": (ros_names.TF_STATIC, "tf2_msgs/msg/TFMessage"),
    "cmd_vel": (ros_names.CMD_VEL, "geometry_msgs/msg/Twist"),
    "collision": (ros_names.COLLISION, "std_msgs/msg/Bool"),
    "goal": (ros_names.GOAL, "geometry_msgs/msg/PoseStamped"),
    "plan": (ros_names.PLAN, "nav_msgs/msg/Path"),
    "model_states": (ros_names.MODEL_STATES, "gazebo_msgs/msg/ModelStates"),
    "collision_dynamic": (ros_names.COLLISION_DYNAMIC, "std_msgs/msg/Bool"),
    "run_meta": (ros_names.RUN_META, "std_msgs/msg/String"),
}
"""Recorder key -> (topic, message type); the names live in :mod:`ros_jackal_ext.ros_names`."""
ODOM_FRAME, BASE_FRAME = ros_names.ODOM_FRAME, ros_names.BASE_FRAME
_TF_MESSAGE = "geometry_msgs/TransformStamped[] transforms\n"
MODEL_STATES_MSG = ("string[] name\ngeometry_msgs/Pose[] pose\ngeometry_msgs/Twist[] twist\n")
"""gazebo_msgs/ModelStates without its comments (what its md5sum is computed from)."""
ROBOT_MODEL = "jackal"


def typestore() -> Any:
    """The ROS1_NOETIC typestore plus tf2_msgs/TFMessage (which rosbags does not ship)."""
    store = get_typestore(Stores.ROS1_NOETIC)
    store.register(get_types_from_msg(_TF_MESSAGE, "tf2_msgs/msg/TFMessage"))
    if "gazebo_msgs/msg/ModelStates" not in store.types:
        store.register(get_types_from_msg(MODEL_STATES_MSG, "gazebo_msgs/msg/ModelStates"))
    return store


def _ros_definition(msgtype: str) -> tuple[str | None, str | None]:
    """ROS's (full text, md5sum) of ``pkg/msg/Name`` from its genpy class, if installed."""
    package, _, name = msgtype.split("/")
    try:
        cls = getattr(importlib.import_module(f"{package}.msg"), name)
    except (ImportError, AttributeError):
        return None, None
    return str(cls._full_text), str(cls._md5sum)


def stamp_ns(t: float) -> int:
    """Sim seconds -> integer nanoseconds (bag record time and header stamps)."""
    return round(t * 1e9)


class BagRecorder:
    """``with BagRecorder(path) as bag: bag.goal(...); bag.state(...); bag.command(...)``.

    Args:
        path: the bag to write (``.bag``); ``<path>.active`` while open.
        lidar: the scan geometry written into every LaserScan.
        scan_period: seconds between scans (LaserScan.scan_time), the control step.
        meta: how the run was made (``preset``, ``model``, ``planner``), written once with the
            goal on ``/ros_jackal_ext/run_meta`` so that ``analyze`` scores the bag as it was
            scored live.

    Raises:
        FileExistsError: on open, when ``path`` or ``<path>.active`` exists.
    """

    def __init__(self, path: str | Path, lidar: LidarConfig | None = None,
                 scan_period: float = 0.2, meta: Mapping[str, Any] | None = None) -> None:
        self.path = Path(path)
        self.meta = dict(meta) if meta is not None else None
        self.active = self.path.with_name(self.path.name + ".active")
        self.lidar = lidar or LidarConfig()
        self.scan_period = scan_period
        self._store = typestore()
        self._t = self._store.types
        self._writer: Writer | None = None
        self._connections: dict[str, Any] = {}
        self._seq: dict[str, int] = {}

    def __enter__(self) -> BagRecorder:
        self.open()
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close(complete=exc_type is None)

    def open(self) -> None:
        """Create ``<path>.active``."""
        for existing in (self.path, self.active):
            if existing.exists():
                msg = f"{existing}: refusing to overwrite an existing bag"
                raise FileExistsError(msg)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._writer = Writer(self.active)
        self._writer.open()

    def close(self, *, complete: bool = True) -> None:
        """Finish the bag; rename ``.active`` to the final name if ``complete``."""
        if self._writer is None:
            return
        self._writer.close()
        self._writer = None
        if complete:
            with self.active.open("rb") as handle:
                os.fsync(handle.fileno())
            os.link(self.active, self.path)  # fails rather than clobber a bag made meanwhile
            self.active.unlink()

    # -- messages -------------------------------------------------------------------------------
    def goal(self, t: float, x: float, y: float, yaw: float = 0.0) -> None:
        """The navigation goal (odom frame), and the static laser mount."""
        msg = self._t["geometry_msgs/msg/PoseStamped"](self._header("goal", t, ODOM_FRAME),
                                                       self._pose(x, y, yaw))
        self._write("goal", t, msg)
        if self.meta is not None and "run_meta" not in self._connections:
            self._write("run_meta", t, self._t["std_msgs/msg/String"](json.dumps(self.meta)))
        mount = self._transform(t, BASE_FRAME, self.lidar.frame_id, self.lidar.mount_x,
                                self.lidar.mount_y, 0.0)
        self._write("tf_static", t, self._t["tf2_msgs/msg/TFMessage"]([mount]))

    def state(self, t: float, pose: Pose2D, velocity: tuple[float, float], scan: np.ndarray,
              collided: bool) -> None:
        """Odometry, odom->base_link TF, the scan and the collision flag at sim time ``t``."""
        t_ = self._t
        odom = t_["nav_msgs/msg/Odometry"](
            self._header("odom", t, ODOM_FRAME), BASE_FRAME,
            t_["geometry_msgs/msg/PoseWithCovariance"](self._pose(pose.x, pose.y, pose.yaw),
                                                       np.zeros(36)),
            t_["geometry_msgs/msg/TwistWithCovariance"](self._twist(*velocity), np.zeros(36)))
        self._write("odom", t, odom)
        tf = self._transform(t, ODOM_FRAME, BASE_FRAME, pose.x, pose.y, pose.yaw)
        self._write("tf", t, t_["tf2_msgs/msg/TFMessage"]([tf]))
        lidar = self.lidar
        self._write("scan", t, t_["sensor_msgs/msg/LaserScan"](
            self._header("scan", t, lidar.frame_id), lidar.angle_min, lidar.angle_max,
            lidar.angle_increment, 0.0, self.scan_period, lidar.range_min, lidar.range_max,
            np.ascontiguousarray(scan, dtype=np.float32), np.zeros(0, dtype=np.float32)))
        self._write("collision", t, t_["std_msgs/msg/Bool"](bool(collided)))

    def model_states(self, t: float, pose: Pose2D, velocity: tuple[float, float],
                     obstacles: Sequence[ObstacleState], dynamic_collision: bool) -> None:
        """The robot and the present moving obstacles (world frame), and the contact kind."""
        present = [o for o in obstacles if o.present]
        vec = self._t["geometry_msgs/msg/Vector3"]
        v, w = velocity
        twists = [self._t["geometry_msgs/msg/Twist"](
            vec(v * math.cos(pose.yaw), v * math.sin(pose.yaw), 0.0), vec(0.0, 0.0, w))]
        twists += [self._t["geometry_msgs/msg/Twist"](vec(o.vx, o.vy, 0.0), vec(0.0, 0.0, 0.0))
                   for o in present]
        poses = [self._pose(pose.x, pose.y, pose.yaw)]
        poses += [self._pose(o.x, o.y, o.yaw) for o in present]
        self._write("model_states", t, self._t["gazebo_msgs/msg/ModelStates"](
            [ROBOT_MODEL, *(o.name for o in present)], poses, twists))
        self._write("collision_dynamic", t, self._t["std_msgs/msg/Bool"](bool(dynamic_collision)))

    def command(self, t: float, v: float, w: float) -> None:
        """The velocity command sent at ``t``."""
        self._write("cmd_vel", t, self._twist(v, w))

    def plan(self, t: float, points: np.ndarray) -> None:
        """The global plan (N, 2) in the odom frame, headings along the path."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        yaw = np.arctan2(*np.diff(pts, axis=0, append=pts[-1:]).T[::-1]) if len(pts) else []
        poses = [self._t["geometry_msgs/msg/PoseStamped"](
            self._header_only(t, ODOM_FRAME, i), self._pose(float(p[0]), float(p[1]), float(a)))
            for i, (p, a) in enumerate(zip(pts, yaw, strict=True))]
        self._write("plan", t, self._t["nav_msgs/msg/Path"](
            self._header("plan", t, ODOM_FRAME), poses))

    # -- helpers --------------------------------------------------------------------------------
    def _write(self, key: str, t: float, msg: Any) -> None:
        if self._writer is None:
            msg_ = f"{self.path}: expected an open recorder, got a closed one"
            raise RuntimeError(msg_)
        topic, msgtype = TOPICS[key]
        if key not in self._connections:  # topics appear when first used (the plan may not)
            msgdef, md5sum = _ros_definition(msgtype)
            self._connections[key] = self._writer.add_connection(
                topic, msgtype, typestore=self._store, msgdef=msgdef, md5sum=md5sum,
                latching=1 if key == "tf_static" else None)
        data = self._store.serialize_ros1(msg, msgtype)
        self._writer.write(self._connections[key], stamp_ns(t), data)

    def _header(self, key: str, t: float, frame: str) -> Any:
        seq = self._seq.get(key, 0)
        self._seq[key] = seq + 1
        return self._header_only(t, frame, seq)

    def _header_only(self, t: float, frame: str, seq: int) -> Any:
        sec, nsec = divmod(stamp_ns(t), 1_000_000_000)
        return self._t["std_msgs/msg/Header"](seq, self._t["builtin_interfaces/msg/Time"](
            sec, nsec), frame)

    def _pose(self, x: float, y: float, yaw: float) -> Any:
        t_ = self._t
        return t_["geometry_msgs/msg/Pose"](
            t_["geometry_msgs/msg/Point"](x, y, 0.0),
            t_["geometry_msgs/msg/Quaternion"](0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw)))

    def _twist(self, v: float, w: float) -> Any:
        vec = self._t["geometry_msgs/msg/Vector3"]
        return self._t["geometry_msgs/msg/Twist"](vec(v, 0.0, 0.0), vec(0.0, 0.0, w))

    def _transform(self, t: float, parent: str, child: str, x: float, y: float,
                   yaw: float) -> Any:
        t_ = self._t
        header = self._header(f"tf:{child}", t, parent)
        rotation = t_["geometry_msgs/msg/Quaternion"](0.0, 0.0, math.sin(0.5 * yaw),
                                                      math.cos(0.5 * yaw))
        return t_["geometry_msgs/msg/TransformStamped"](
            header, child, t_["geometry_msgs/msg/Transform"](
                t_["geometry_msgs/msg/Vector3"](x, y, 0.0), rotation))
