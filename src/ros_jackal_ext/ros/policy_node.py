"""Deploy a trained actor: scan + odometry + goal in, /cmd_vel out (``rosrun ... policy_node``).

The observation is built by the env's own function (``envs.observation.build_observation``, with
the env's config), so the scaling the policy was trained on cannot drift; the command is the
policy's output clipped to the env's action box, as ``env.step`` clips it. No env or simulator
is built: the node needs only the config. Runs on ROS time
(simulated with our sim node or Gazebo, wall time on a robot).

Parameters (read once at start into :class:`PolicyNodeConfig`):
    ~policy (str, required): a shipped model name (``extended_fast`` means
        ``models/extended_fast.safetensors``) or an actor file written by ``save_policy``; a
        relative path is relative to the package root, e.g. a README run's
        ``runs/td3_extended/seed_14/logs/policy.safetensors``.
    ~rate (float, 0 = the policy's own): control rate (Hz); 0 runs the policy at the rate it was
        trained at, 1 / the ``time_step`` its file records (5 Hz for files without one).
    ~scan_timeout (float, 0.5 s): stop when the newest scan is older than this.
    ~stop_on_collision (bool, true): stop (status ``collided``) on a true /collision.
    ~env (dict, {}): env keyword arguments the policy was trained with (laser_clip, min_v, ...).
Publishers:
    /cmd_vel (geometry_msgs/Twist, ~rate Hz while running; one zero twist when stopping),
    ~goal_marker (visualization_msgs/Marker, latched), ~status (std_msgs/String, latched):
    idle, navigating, reached, collided, scan_lost.
Subscribers:
    /front/scan (sensor_msgs/LaserScan), /odometry/filtered (nav_msgs/Odometry),
    /move_base_simple/goal (geometry_msgs/PoseStamped, RViz's "2D Nav Goal"; frame odom),
    /collision (std_msgs/Bool).
"""

from __future__ import annotations

import math
import sys
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import rospy
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool, String
from visualization_msgs.msg import Marker

from ros_jackal_ext import ros_names
from ros_jackal_ext.config import from_dict, spec
from ros_jackal_ext.envs.env_config import EnvConfig, env_config
from ros_jackal_ext.envs.observation import OBS_SIZE, build_observation
from ros_jackal_ext.errors import ConfigError, RosJackalExtError
from ros_jackal_ext.paths import is_model_name, package_root, resolve_model
from ros_jackal_ext.rl_algos import load_policy
from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.sim.geometry import Pose2D

__all__ = ["PolicyNode", "PolicyNodeConfig", "main"]


@dataclass(frozen=True)
class PolicyNodeConfig:
    """The policy node's private parameters."""

    policy: str = spec(doc="actor file (safetensors, from save_policy)")
    rate: float = spec(0.0, doc="control rate (Hz); 0: the policy's own, 1 / its time_step",
                       low=0.0)
    scan_timeout: float = spec(0.5, doc="stop when the newest scan is older (s)", low=0.0,
                               low_open=True)
    stop_on_collision: bool = spec(True, doc="stop on a true /collision until the next goal")
    env: dict[str, Any] = spec(default_factory=dict,  # noqa: RUF009  (spec builds a field)
                               doc="the env's keyword arguments")


class PolicyNode:
    """Runs the actor at ``rate`` (Hz) towards the latest goal; see the module docstring."""

    def __init__(self, config: PolicyNodeConfig) -> None:
        self.config = config
        self.policy = load_policy(_resolve_model(config.policy))
        self.env_config: EnvConfig = env_config(config.env, where="policy_node ~env")
        env = self.env_config  # the env's action box, as env.step clips to it
        self._low = np.array([env.min_v, env.min_w], dtype=np.float32)
        self._high = np.array([env.max_v, env.max_w], dtype=np.float32)
        if self.policy.sizes.flat_obs_dim != OBS_SIZE:
            msg = (f"expected an actor for {OBS_SIZE} observations (stack_frame 1), "
                   f"got {self.policy.sizes.flat_obs_dim}")
            raise ConfigError(msg, where=config.policy, field="sizes")
        self._lock = threading.Lock()
        self._scan: Any = None
        self._scan_time: rospy.Time | None = None
        self._pose: Pose2D | None = None
        self._goal: Pose2D | None = None
        self._last_action = (0.0, 0.0)
        self._status = ""
        self._cmd_pub = rospy.Publisher(ros_names.CMD_VEL, Twist, queue_size=1, tcp_nodelay=True)
        self._status_pub = rospy.Publisher("~status", String, queue_size=1, latch=True)
        self._marker_pub = rospy.Publisher("~goal_marker", Marker, queue_size=1, latch=True)
        rospy.Subscriber(ros_names.SCAN, conv.NumpyLaserScan, self._on_scan, queue_size=1,
                         tcp_nodelay=True)
        rospy.Subscriber(ros_names.ODOM, Odometry, self._on_odom, queue_size=1, tcp_nodelay=True)
        rospy.Subscriber(ros_names.GOAL, PoseStamped, self._on_goal, queue_size=1)
        rospy.Subscriber(ros_names.COLLISION, Bool, self._on_collision, queue_size=10)
        self._set_status("idle")
        self.rate = config.rate or 1.0 / self.policy.time_step
        self._timer = rospy.Timer(rospy.Duration(1.0 / self.rate), self._on_tick)

    def _on_scan(self, msg: Any) -> None:
        with self._lock:
            self._scan, self._scan_time = msg.ranges, rospy.Time.now()

    def _on_odom(self, msg: Odometry) -> None:
        with self._lock:
            self._pose = conv.pose2d_from_msg(msg.pose.pose)

    def _on_goal(self, msg: PoseStamped) -> None:
        goal = conv.pose2d_from_msg(msg.pose)
        if msg.header.frame_id not in ("", ros_names.ODOM_FRAME):
            rospy.logwarn("goal frame %s taken as %s (no localisation: mapless navigation)",
                          msg.header.frame_id, ros_names.ODOM_FRAME)
        with self._lock:
            self._goal, self._last_action = goal, (0.0, 0.0)
        self._publish_marker(goal)
        self._set_status("navigating")

    def _on_collision(self, msg: Bool) -> None:
        if msg.data and self.config.stop_on_collision and self._status == "navigating":
            self._stop("collided")

    def _on_tick(self, _event: object) -> None:
        with self._lock:
            scan, scan_time, pose, goal = self._scan, self._scan_time, self._pose, self._goal
            last_v, last_w = self._last_action
        if goal is None or pose is None or self._status != "navigating":
            return
        if scan is None or (rospy.Time.now() - scan_time).to_sec() > self.config.scan_timeout:
            self._stop("scan_lost")
            return
        dx, dy = goal.x - pose.x, goal.y - pose.y
        if math.hypot(dx, dy) < self.env_config.success_radius:
            self._stop("reached")
            return
        obs = build_observation(self.env_config, np.asarray(scan, dtype=np.float32), pose, dx, dy,
                                last_v, last_w)
        v, w = (float(a) for a in np.clip(self.policy(obs), self._low, self._high))
        with self._lock:
            self._last_action = (v, w)
        self._cmd_pub.publish(conv.twist_msg(v, w))

    def _stop(self, status: str) -> None:
        self._cmd_pub.publish(conv.twist_msg(0.0, 0.0))
        with self._lock:
            self._last_action = (0.0, 0.0)
        self._set_status(status)

    def _set_status(self, status: str) -> None:
        if status != self._status:
            self._status = status
            self._status_pub.publish(String(status))
            rospy.loginfo("policy_node: %s", status)

    def _publish_marker(self, goal: Pose2D) -> None:
        marker = Marker()
        marker.header.frame_id = ros_names.ODOM_FRAME
        marker.header.stamp = rospy.Time.now()
        marker.ns, marker.id = "goal", 0
        marker.type, marker.action = Marker.CYLINDER, Marker.ADD
        marker.pose = conv.pose_msg(goal)
        radius = self.env_config.success_radius
        marker.scale.x = marker.scale.y = 2.0 * radius
        marker.scale.z = 0.05
        marker.color.r, marker.color.g, marker.color.b, marker.color.a = 0.1, 0.8, 0.2, 0.6
        self._marker_pub.publish(marker)


def _resolve_model(name: str) -> Path:
    """Resolve ``~policy``: a model name to models/, relative paths from the package root.

    The package root, not roslaunch's ~/.ros, is where the README's ``ros_jackal_ext train``
    writes ``runs/<config>/seed_<N>/logs/``. An unknown name lists the shipped ones.
    """
    if is_model_name(name):
        return resolve_model(name)
    path = Path(name)
    if not path.is_absolute():
        path = package_root() / path
    if not path.is_file():
        msg = ("no such actor file; train one first (README: ros_jackal_ext train --config "
               "configs/td3_extended.yaml) or pass model:=FILE")
        raise ConfigError(msg, where=path, field="~policy")
    return path


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``scripts/policy_node``."""
    rospy.init_node("policy_node", argv=argv if argv is not None else sys.argv)
    try:
        config = from_dict(PolicyNodeConfig, rospy.get_param("~", {}),
                           where=f"{rospy.get_name()} ~params")
        PolicyNode(config)
    except RosJackalExtError as err:
        rospy.logfatal(str(err))
        return 2
    rospy.spin()
    return 0
