"""The navigation stack as a move_base-compatible node (``rosrun ros_jackal_ext nav_node``).

What ``barn`` and ``evaluate`` measure is what this node runs: the same
:class:`~ros_jackal_ext.navigation.stack.NavigationStack` (driver, optional mapless planner,
optional recovery), handed the newest scan, the odometry pose and the ROS time since the goal
every control period, its command published on ``/cmd_vel``. No env or simulator is built. The
node works in ``odom`` only: goals are transformed into it, the odometry is in it, so it is
right whether ``odom`` starts at the world origin or where the robot started.

Goals come from an actionlib server ``/move_base`` (``move_base_msgs/MoveBaseAction``, what the
BARN Challenge's ``run.py`` and move_base clients send) and from ``/move_base_simple/goal``
(RViz's 2D Nav Goal); a new goal of either kind preempts the one being pursued. A goal ends:

* SUCCEEDED: the odometry is within the env's ``success_radius`` (0.5 m) of the goal;
* ABORTED: a true ``/collision`` (``~stop_on_collision``); no scan for ``~scan_timeout`` or no
  odometry for ``~odom_timeout`` (a lost sensor); a stall: no new least distance to the goal,
  by the recovery rule's 0.5 m, for ``~stall_timeout`` s; or a goal it cannot pursue (a frame TF
  cannot bring into ``odom`` within ``~transform_timeout`` wall seconds, non-finite
  coordinates, no odometry yet, a ``~policy`` or ``~planner`` that could not be loaded), with
  the reason as the result's text;
* PREEMPTED: a cancel, or a new goal.

Every ending stops the robot (one zero twist) and is one log line and one ``~status`` message.
A bad ``~policy`` or ``~planner`` is logged once at start and every goal is aborted with it: the
node keeps serving, so a client learns why instead of waiting for a server that never comes.
All actionlib calls happen on the control timer's thread; callbacks only hand it their message.

Parameters (read once at start into :class:`NavNodeConfig`):
    ~policy (str, extended_fast): the driver, as ``--model`` names it: a shipped model name, an
        actor file (relative paths start at the package root), ``NAME+dwa`` or ``dwa``.
    ~planner (str, none): ``none``, ``global`` or ``recovery``, as ``--planner``.
    ~lookahead (float, 1 m): the planner's local goal distance (ignored with ``none``).
    ~rate (float, 0 = the driver's own): control rate (Hz); 0 is 1 / the ``time_step`` the actor
        file records (5 Hz for files without one), the period it was trained at.
    ~scan_timeout, ~odom_timeout (float, 0.5 s), ~stall_timeout (float, 20 s),
    ~transform_timeout (float, 0.5 s), ~stop_on_collision (bool, true),
    ~env (dict, {}): the env keyword arguments the policy was trained with (laser_clip, ...).
Publishers:
    /cmd_vel (geometry_msgs/Twist, at the rate while a goal is pursued), /move_base/NavfnROS/plan
    (nav_msgs/Path in ``odom``, at every replan), /move_base/{status,feedback,result} (actionlib;
    feedback: the odometry pose), ~goal_marker (visualization_msgs/Marker, latched), ~status
    (std_msgs/String, latched): idle, navigating, reached, collided, scan_lost (also a scan of
    another size than 720 beams), odom_lost, stalled, preempted, rejected, error (an exception
    in a control period: the goal is aborted, the node keeps serving).
Subscribers:
    /front/scan (sensor_msgs/LaserScan; NaN and inf ranges are read as build_observation reads
    them), /odometry/filtered (nav_msgs/Odometry), /move_base_simple/goal
    (geometry_msgs/PoseStamped), /move_base/{goal,cancel} (actionlib), /collision (std_msgs/Bool),
    /tf, /tf_static.
"""

from __future__ import annotations

import math
import sys
import threading
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalID  # type: ignore[import-untyped]
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from nav_msgs.msg import Path as PathMsg
from std_msgs.msg import Bool, Header, String
from visualization_msgs.msg import Marker

from ros_jackal_ext import ros_names
from ros_jackal_ext.config import from_dict, spec
from ros_jackal_ext.envs.env_config import EnvConfig, env_config
from ros_jackal_ext.envs.observation import NUM_BEAMS
from ros_jackal_ext.errors import ConfigError, RosJackalExtError
from ros_jackal_ext.navigation.dwa import DWA_NAME, SHIELD_SUFFIX, load_driver
from ros_jackal_ext.navigation.planner import PlannerConfig
from ros_jackal_ext.navigation.stack import NavigationStack, planner_mode
from ros_jackal_ext.paths import is_model_name, package_root, resolve_model
from ros_jackal_ext.rl_algos.serialize import LEGACY_TIME_STEP
from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.sim.geometry import Pose2D
from ros_jackal_ext.sim.lidar import LidarConfig

__all__ = ["ACTION", "NavNode", "NavNodeConfig", "main", "resolve_model_path"]

ACTION = "/move_base"
"""The action namespace: move_base's, which clients (the BARN Challenge's run.py) expect."""


def _sleep_to_boundary(period: float) -> None:
    """Until the clock reaches a multiple of ``period``, so the control timer ticks on them.

    A paced sim node (docs/deploy.md) holds its clock at those multiples until the period's
    command has arrived. A timer started between two of them computes from a state up to a
    period old and sends its command late: in a paced BARN run that once cost a collision.
    Without a clock yet (sim time 0) a timer started now ticks on the multiples anyway.
    """
    now = rospy.get_time()
    if now <= 0.0:
        return
    target = math.ceil(now / period - 1e-9) * period
    try:
        rospy.sleep(target - now)
    except rospy.ROSInterruptException:  # shut down while waiting: the node is ending anyway
        return


@dataclass(frozen=True)
class NavNodeConfig:
    """The nav node's private parameters."""

    policy: str = spec("extended_fast", doc="the driver, as --model names it")
    planner: str = spec("none", doc="none | global | recovery, as --planner")
    lookahead: float = spec(PlannerConfig().lookahead, doc="local goal distance (m); planners only",
                            low=0.0)
    rate: float = spec(0.0, doc="control rate (Hz); 0: the driver's own, 1 / its time_step",
                       low=0.0)
    scan_timeout: float = spec(0.5, doc="abort when the newest scan is older (s)", low=0.0,
                               low_open=True)
    odom_timeout: float = spec(0.5, doc="abort when the newest odometry is older (s)", low=0.0,
                               low_open=True)
    stall_timeout: float = spec(20.0, doc="abort after this long without progress (s)", low=0.0,
                                low_open=True)
    transform_timeout: float = spec(0.5, doc="wait this long for a goal's TF (wall s)", low=0.0)
    stop_on_collision: bool = spec(True, doc="abort on a true /collision")
    env: dict[str, Any] = spec(default_factory=dict,  # noqa: RUF009  (spec builds a field)
                               doc="the env's keyword arguments")


@dataclass
class _Goal:
    """The goal being pursued: where (odom), its action handle (None: a simple goal), since."""

    pose: Pose2D
    handle: Any
    start: rospy.Time


class NavNode:
    """Serves goals with the navigation stack at ``rate`` (Hz); see the module docstring."""

    def __init__(self, config: NavNodeConfig) -> None:
        self.config = config
        self.env_config: EnvConfig = env_config(config.env, where=f"{rospy.get_name()} ~env")
        self.stack, self.unusable = _load_stack(config, self.env_config)
        if self.stack is None:
            rospy.logerr("%s: cannot navigate, every goal is aborted: %s", rospy.get_name(),
                         self.unusable)
        self._lock = threading.Lock()
        self._events: deque[tuple[str, Any]] = deque()  # goals and cancels, for the timer
        self._scan: np.ndarray | None = None
        self._scan_time: rospy.Time | None = None
        self._pose: Pose2D | None = None
        self._pose_time: rospy.Time | None = None
        self._collided = False
        self._goal: _Goal | None = None  # owned by the timer's thread
        self._plan: np.ndarray | None = None  # the plan last published
        self._status = ""
        self._tf = tf2_ros.Buffer()
        self._tf_listener = tf2_ros.TransformListener(self._tf)
        self._cmd_pub = rospy.Publisher(ros_names.CMD_VEL, Twist, queue_size=1, tcp_nodelay=True)
        self._plan_pub = rospy.Publisher(ros_names.PLAN, PathMsg, queue_size=1)
        self._status_pub = rospy.Publisher("~status", String, queue_size=1, latch=True)
        self._marker_pub = rospy.Publisher("~goal_marker", Marker, queue_size=1, latch=True)
        self._server, self._feedback = _action_server(self._on_action_goal, self._on_cancel)
        if self._server is not None:  # beside the server's own: a cancel that matches nothing
            rospy.Subscriber(f"{ACTION}/cancel", GoalID, self._on_cancel_message, queue_size=10)
        rospy.Subscriber(ros_names.SCAN, conv.NumpyLaserScan, self._on_scan, queue_size=1,
                         tcp_nodelay=True)
        rospy.Subscriber(ros_names.ODOM, Odometry, self._on_odom, queue_size=1, tcp_nodelay=True)
        rospy.Subscriber(ros_names.GOAL, PoseStamped, self._on_simple_goal, queue_size=1)
        rospy.Subscriber(ros_names.COLLISION, Bool, self._on_collision, queue_size=10)
        self._set_status("idle")
        period = self.stack.driver.time_step if self.stack is not None else LEGACY_TIME_STEP
        self.rate = config.rate or 1.0 / period
        _sleep_to_boundary(1.0 / self.rate)
        self._timer = rospy.Timer(rospy.Duration(1.0 / self.rate), self._on_tick)

    # -- callbacks: they only hand their message to the timer ---------------------------------

    def _on_scan(self, msg: Any) -> None:
        with self._lock:
            self._scan, self._scan_time = msg.ranges, rospy.Time.now()

    def _on_odom(self, msg: Odometry) -> None:
        with self._lock:
            self._pose, self._pose_time = conv.pose2d_from_msg(msg.pose.pose), rospy.Time.now()

    def _on_collision(self, msg: Bool) -> None:
        if msg.data:
            with self._lock:
                self._collided = True

    def _on_simple_goal(self, msg: PoseStamped) -> None:
        self._post("goal", (None, msg))

    def _on_action_goal(self, handle: Any) -> None:
        self._post("goal", (handle, handle.get_goal().target_pose))

    def _on_cancel(self, handle: Any) -> None:
        self._post("cancel", handle)

    def _on_cancel_message(self, _msg: object) -> None:
        with self._lock:
            idle = self._goal is None and not any(kind == "goal" for kind, _ in self._events)
        if idle:
            rospy.loginfo("%s: a cancel with no goal being pursued: nothing to cancel",
                          rospy.get_name())

    def _post(self, kind: str, item: Any) -> None:
        with self._lock:
            self._events.append((kind, item))

    # -- the control timer ----------------------------------------------------------------------

    def _on_tick(self, _event: object) -> None:
        with self._lock:
            events = list(self._events)
            self._events.clear()
        for kind, item in events:
            if kind == "goal":
                self._start(*item)
            elif self._goal is not None and self._goal.handle == item:  # a cancel of this goal
                self._finish("preempted", "canceled by the client")
        if self._goal is not None:
            try:
                self._drive(self._goal)
            except Exception as err:  # the timer's thread must outlive a bad period
                rospy.logerr("%s: control period failed: %r", rospy.get_name(), err)
                if self._goal is not None:
                    self._finish("error", f"error: {err!r}")

    def _drive(self, goal: _Goal) -> None:
        """One control period towards ``goal``: end it, or command, plan and feed back."""
        stack = self.stack
        assert stack is not None, "a goal without a stack"
        with self._lock:
            scan, scan_time, pose, pose_time = (self._scan, self._scan_time, self._pose,
                                                self._pose_time)
            collided = self._collided
        now = rospy.Time.now()
        cfg = self.config
        if collided and cfg.stop_on_collision:
            self._finish("collided", "collision: /collision reported a contact")
        elif scan is None or scan_time is None or (now - scan_time).to_sec() > cfg.scan_timeout:
            self._finish("scan_lost", f"scan lost: none on {ros_names.SCAN} for "
                                      f"{cfg.scan_timeout:g} s")
        elif pose is None or pose_time is None or (now - pose_time).to_sec() > cfg.odom_timeout:
            self._finish("odom_lost", f"odometry lost: none on {ros_names.ODOM} for "
                                      f"{cfg.odom_timeout:g} s")
        elif len(scan) != NUM_BEAMS:
            self._finish("scan_lost", f"scan has {len(scan)} beams, expected {NUM_BEAMS} (the "
                                      "training geometry, docs/deploy.md)")
        elif (distance := math.hypot(goal.pose.x - pose.x, goal.pose.y - pose.y)
              ) < self.env_config.success_radius:
            self._finish("reached", f"reached: {distance:.2f} m from the goal")
        elif stack.stalled_s >= cfg.stall_timeout:
            self._finish("stalled", f"stalled: not {stack.progress.step_m:g} m nearer the goal "
                                    f"in {cfg.stall_timeout:g} s")
        else:
            v, w = stack.command(np.asarray(scan, dtype=np.float32), pose,
                                 (now - goal.start).to_sec())
            self._cmd_pub.publish(conv.twist_msg(v, w))
            self._publish_plan(stack.plan())
            if goal.handle is not None and self._feedback is not None:
                goal.handle.publish_feedback(self._feedback(base_position=self._stamped(pose)))

    def _start(self, handle: Any, target: PoseStamped) -> None:
        """Pursue a new goal (preempting the current one), or abort it with the reason why not."""
        if self._goal is not None:
            self._finish("preempted", "preempted by a new goal")
        if handle is not None:
            handle.set_accepted("")
        goal, reason = self._in_odom(target)
        with self._lock:
            pose = self._pose
            self._collided = False  # a contact before the goal is not this goal's
        if self.stack is None or goal is None or pose is None:
            self._reject(handle, self.unusable or reason or f"no odometry on {ros_names.ODOM}")
            return
        self.stack.reset(pose, (goal.x, goal.y))
        self._goal, self._plan = _Goal(goal, handle, rospy.Time.now()), None
        self._publish_marker(goal)
        self._set_status("navigating")

    def _in_odom(self, target: PoseStamped) -> tuple[Pose2D | None, str]:
        """The goal's point in ``odom``, or None and why not (a frame TF cannot reach, a NaN)."""
        p = target.pose.position
        if not (math.isfinite(p.x) and math.isfinite(p.y)):
            return None, f"goal ({p.x}, {p.y}) is not a finite point"
        frame = target.header.frame_id.lstrip("/")
        if frame in ("", ros_names.ODOM_FRAME):
            return Pose2D(p.x, p.y, 0.0), ""
        pause = threading.Event()  # waits on the wall clock: sim time may stand still
        waited, step = 0.0, 0.02
        while not self._tf.can_transform(ros_names.ODOM_FRAME, frame, rospy.Time(0)):
            if waited >= self.config.transform_timeout:
                return None, (f"goal frame {frame!r}: no transform to {ros_names.ODOM_FRAME} "
                              f"within {self.config.transform_timeout:g} s")
            pause.wait(step)
            waited += step
        tf = self._tf.lookup_transform(ros_names.ODOM_FRAME, frame, rospy.Time(0)).transform
        yaw = conv.yaw_from_quaternion(tf.rotation)
        c, s = math.cos(yaw), math.sin(yaw)
        x, y = tf.translation.x + c * p.x - s * p.y, tf.translation.y + s * p.x + c * p.y
        if not (math.isfinite(x) and math.isfinite(y)):
            return None, f"goal frame {frame!r}: its transform to odom is not finite"
        return Pose2D(x, y, 0.0), ""

    # -- endings and outputs ----------------------------------------------------------------------

    def _finish(self, status: str, text: str) -> None:
        """End the current goal: stop, one log line, the status and the action's state."""
        goal = self._goal
        assert goal is not None
        self._goal = None
        self._cmd_pub.publish(conv.twist_msg(0.0, 0.0))
        log = rospy.loginfo if status in ("reached", "preempted") else rospy.logwarn
        log("%s: goal (%.2f, %.2f) %s", rospy.get_name(), goal.pose.x, goal.pose.y, text)
        self._set_status(status)
        if goal.handle is None:
            return
        if status == "reached":
            goal.handle.set_succeeded(None, text)
        elif status == "preempted":
            goal.handle.set_canceled(None, text)
        else:
            goal.handle.set_aborted(None, text)

    def _reject(self, handle: Any, reason: str) -> None:
        rospy.logwarn("%s: goal rejected: %s", rospy.get_name(), reason)
        self._set_status("rejected")
        if handle is not None:
            handle.set_aborted(None, reason)

    def _set_status(self, status: str) -> None:
        if status != self._status:
            self._status = status
            self._status_pub.publish(String(status))

    def _stamped(self, pose: Pose2D) -> PoseStamped:
        msg = PoseStamped(header=Header(frame_id=ros_names.ODOM_FRAME, stamp=rospy.Time.now()))
        msg.pose = conv.pose_msg(pose)
        return msg

    def _publish_plan(self, plan: np.ndarray | None) -> None:
        """Publish a new plan (once per replan, as navfn) as a nav_msgs/Path in odom."""
        if plan is None or not len(plan) or plan is self._plan:
            return
        self._plan = plan
        msg = PathMsg(header=Header(frame_id=ros_names.ODOM_FRAME, stamp=rospy.Time.now()))
        msg.poses = [self._stamped(Pose2D(float(x), float(y), 0.0)) for x, y in plan]
        self._plan_pub.publish(msg)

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


def _action_server(on_goal: Any, on_cancel: Any) -> tuple[Any, Any]:
    """The started ``/move_base`` server and the feedback type; (None, None) without the types.

    ``move_base_msgs`` is built in catkin_ws (Debian has none); a workspace without it still
    serves ``/move_base_simple/goal``, and says so once.
    """
    try:
        import actionlib  # type: ignore[import-untyped]  # deferred: optional, as below
        from move_base_msgs.msg import (  # type: ignore[import-untyped]  # deferred: optional
            MoveBaseAction,
            MoveBaseFeedback,
        )
    except ImportError as err:
        rospy.logwarn("%s: no %s action server (%s); /move_base_simple/goal only",
                      rospy.get_name(), ACTION, err)
        return None, None
    server = actionlib.ActionServer(ACTION, MoveBaseAction, on_goal, on_cancel, auto_start=False)
    server.start()
    return server, MoveBaseFeedback


def _load_stack(config: NavNodeConfig, env: EnvConfig) -> tuple[NavigationStack | None, str]:
    """The stack ``~policy`` and ``~planner`` name, or None and the one-line reason."""
    where = f"{rospy.get_name()} ~params"
    try:
        planner, recovery = planner_mode(config.planner,
                                         None if config.planner == "none" else config.lookahead,
                                         where)
        stack = NavigationStack(load_driver(_driver_name(config.policy)), env, planner,
                                recovery)
    except RosJackalExtError as err:
        return None, str(err)
    _rehearse(stack)
    return stack, ""


def _rehearse(stack: NavigationStack) -> None:
    """Drive a few steps on an open scan before the first goal, then forget them.

    The first commands load torch's and numba's kernels (seconds on 2 cores). Against a sim
    node at real_time_factor 10 a second of that is ten simulated seconds of a standing robot,
    so it is paid here, where nobody waits; every goal resets the stack (``_start``).
    """
    scan = np.full(LidarConfig().num_beams, 10.0, dtype=np.float32)
    stack.reset(Pose2D(0.0, 0.0, 0.0), (5.0, 0.0))
    for step in range(3):
        stack.command(scan, Pose2D(0.1 * step, 0.0, 0.0), 0.2 * step)


def _driver_name(model: str) -> str:
    """``~policy`` as load_driver reads it: an actor file (also under ``+dwa``) made absolute."""
    if model == DWA_NAME:
        return model
    shielded = model.endswith(SHIELD_SUFFIX)
    path = resolve_model_path(model.removesuffix(SHIELD_SUFFIX) if shielded else model)
    return f"{path}{SHIELD_SUFFIX}" if shielded else str(path)


def resolve_model_path(name: str) -> Path:
    """Resolve an actor ``~policy``: a model name to models/, relative paths from the package root.

    The package root, not roslaunch's ~/.ros, is where the README's ``ros_jackal_ext train``
    writes ``runs/<config>/seed_<N>/logs/``. An unknown name lists the shipped ones.

    Raises:
        ConfigError: an unknown model name, or no such file.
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


def main(argv: list[str] | None = None, name: str = "nav_node") -> int:
    """Entry point of ``scripts/nav_node``; ``scripts/policy_node`` names it ``policy_node``."""
    rospy.init_node(name, argv=argv if argv is not None else sys.argv)
    try:
        config = from_dict(NavNodeConfig, rospy.get_param("~", {}),
                           where=f"{rospy.get_name()} ~params")
        NavNode(config)
    except RosJackalExtError as err:
        rospy.logfatal(str(err))
        return 2
    rospy.spin()
    return 0
