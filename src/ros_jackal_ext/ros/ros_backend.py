"""The env's :class:`~ros_jackal_ext.envs.backends.Backend` over ROS, as ros_jackal reaches Gazebo.

``step`` publishes the command on ``/cmd_vel``, calls ``/gazebo/unpause_physics``, waits (on the
subscribers' condition variable, bounded by ``timeout_s``; never a sleep) for the scan and the
odometry stamped ``time_step`` after the previous ones, then pauses physics. Against our sim node
in lock-step the node runs exactly that one period and pauses itself, so the transition is the
in-process one: the same ``Simulator.step`` on the same float commands (Twist fields are float64).
Against Gazebo or a real-time sim node the first state at or after the target time is used.
``reset`` pauses, teleports with ``/gazebo/set_model_state`` (zero twist) and waits for the state
the sim node publishes on a teleport (Gazebo publishes none while paused: not supported there).
Every service call has the same ``timeout_s`` deadline (rospy's calls have none), so a hung or
dead node raises SimulatorError naming the service instead of blocking ``env.step`` for good.

Ground truth: the robot's entry in ``/gazebo/model_states`` (world frame), which our sim node
publishes with every state (in lock-step, the period's) and gazebo_ros while physics runs; with
``pose_source="model_state"`` it comes from ``/gazebo/get_model_state`` (one call per step), with
``"odometry"`` from ``/odometry/filtered`` carried into the world (below). The yaw crosses a
quaternion, so it may differ from the in-process yaw in the last bits; x, y, the scan and the
contacts are bit-identical.

Odometry: ``odom`` is not the world (docs/deploy.md, "Frames": it starts where the robot
started and a teleport does not move the odometry's position, as on a Jackal in Gazebo). Each
reset reads the frame off its teleport (:meth:`OdomFrame.seen_at`: the robot is at ``start``
and reads the reset's odometry), and a drifting odometry (imperfections) is carried into the
world with it, where the env expects its belief; that costs the last bits of x and y.

Collisions: ``collided`` is any true ``/collision`` since the step began; ``collision_count`` is
the sim node's ``/collision_count`` (contact events, as in-process), or, where no one publishes it
(Gazebo + jackal_helper, whose /collision only speaks on contact), the number of steps that began
a run of colliding steps. The private roscore + sim node of ``mode="launch"`` is
:class:`~ros_jackal_ext.ros.launcher.SimLaunch`.
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal
from urllib.parse import urlparse

import rosgraph
import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool, UInt32
from std_srvs.srv import Empty, Trigger

from ros_jackal_ext import ros_names
from ros_jackal_ext.config import from_dict, spec
from ros_jackal_ext.envs.backends import Transition
from ros_jackal_ext.errors import SimulatorError
from ros_jackal_ext.paths import resolve_world
from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.ros import dynamic_ros, msgs
from ros_jackal_ext.ros.launcher import SimLaunch, master_up, serves_sim
from ros_jackal_ext.sim.geometry import ObstacleState, Pose2D, World
from ros_jackal_ext.sim.scenario import Scenario
from ros_jackal_ext.sim.sdf import load_world

__all__ = ["RosBackend", "RosOptions"]

_STAMP_TOLERANCE_NS = 1000  # sums of float periods vs. the node's rounded stamps
_TOPICS = {"scan": ros_names.SCAN, "odom": ros_names.ODOM, "collision": ros_names.COLLISION,
           "count": ros_names.COLLISION_COUNT, "models": ros_names.MODEL_STATES,
           "dynamic": ros_names.COLLISION_DYNAMIC}
"""The topic behind each arrival counter of :class:`_Latest`, for the deadline's message."""


def _resolved(folder: str) -> str:
    """A plugin folder as compared and passed on: absolute, '' for none."""
    return str(Path(folder).resolve()) if folder else ""


@dataclass(frozen=True)
class RosOptions:
    """How the ROS backend finds (or starts) its simulator (``gymnasium.make(ros_options=)``)."""

    mode: Literal["auto", "connect", "launch"] = spec(
        "auto", doc="connect to the master at master_uri / $ROS_MASTER_URI, start a private "
        "roscore + sim node (roslaunch on a free port), or auto: connect when a master there "
        "serves /gazebo/unpause_physics, else launch", choices=("auto", "connect", "launch"))
    master_uri: str = spec("", doc="ROS master to connect to ('' = $ROS_MASTER_URI)")
    node: str = spec("/sim_node", doc="name of the sim node (its ~params and ~load_world)")
    lockstep_period: float = spec(0.2, doc="~lockstep_period of a launched node (s): the env's "
                                  "time_step", low=0.0, low_open=True)
    pose_source: Literal["model_states", "model_state", "odometry"] = spec(
        "model_states", doc="ground truth from the /gazebo/model_states topic, the "
        "/gazebo/get_model_state service, or /odometry/filtered carried into the world frame "
        "from the reset's teleport", choices=("model_states", "model_state", "odometry"))
    model_name: str = spec("jackal", doc="Gazebo model name of the robot")
    timeout_s: float = spec(5.0, doc="longest wall wait for a step's state or a service (s)",
                            low=0.0, low_open=True)
    startup_timeout_s: float = spec(60.0, doc="longest wall wait for a launched node (s)",
                                    low=0.0, low_open=True)
    plugins: str = spec("", doc="folder of the model plugins the worlds name (DynaBARN's "
                        "easylibobs_<k>.so): the sim node's ~plugins, and where this backend "
                        "reads the moving obstacles' shapes ('' for none)")


class _Latest:
    """The latest message on each subscribed topic, with arrival counters, under one condition."""

    def __init__(self) -> None:
        self.cv = threading.Condition()
        self.scan: Any = None
        self.odom: Any = None
        self.count = 0
        self.collided_since_mark = False
        self.models: Any = None  # the latest /gazebo/model_states
        self.dynamic = False  # the latest /collision_dynamic
        self.arrivals = {"scan": 0, "odom": 0, "collision": 0, "count": 0, "models": 0,
                         "dynamic": 0}

    def callback(self, topic: str) -> Callable[[Any], None]:
        def store(msg: Any) -> None:
            with self.cv:
                if topic == "scan":
                    self.scan = msg
                elif topic == "odom":
                    self.odom = msg
                elif topic == "collision":
                    self.collided_since_mark |= bool(msg.data)
                elif topic == "models":
                    self.models = msg
                elif topic == "dynamic":
                    self.dynamic = bool(msg.data)
                else:
                    self.count = int(msg.data)
                self.arrivals[topic] += 1
                self.cv.notify_all()
        return store

    def mark(self) -> dict[str, int]:
        with self.cv:
            self.collided_since_mark = False
            return dict(self.arrivals)


class RosBackend:
    """Drive a sim node (or Gazebo) over ROS; see the module docstring.

    Args:
        **options: fields of :class:`RosOptions` (unknown or mistyped ones raise ConfigError).
    """

    def __init__(self, **options: Any) -> None:
        self.options = from_dict(RosOptions, options, where="ros_options")
        self._launch: SimLaunch | None = None
        self._connected = False
        self._worlds: dict[Path, World] = {}
        self._latest = _Latest()
        self._stamp_ns = self._reset_ns = 0
        self._prev_collided = False
        self._edge_count = 0
        self._has_count = False
        self._has_dynamic = False
        self._prev_count = self._dyn_count = 0
        self._world: World | None = None
        self._scenario: Scenario | None = None
        self._self_pausing = False
        self._drift = False  # this episode's odometry drifts (its imperfections)
        self._jitter = 0.0  # this episode's relative period jitter
        self._odom_frame = conv.OdomFrame()  # where odom lies in the world, since the reset
        self._needs_models = False  # wait for /gazebo/model_states with every state

    # -- connection -------------------------------------------------------------------------
    def _connect(self, world: Path) -> None:
        opts = self.options
        uri = opts.master_uri or os.environ.get("ROS_MASTER_URI", "")
        if opts.mode == "launch" or (opts.mode == "auto" and not serves_sim(uri)):
            # rospy binds a process to one master for good (read from the environment at
            # init_node): once bound, launch on that master's port, starting it if it is gone.
            bound = urlparse(rosgraph.get_master_uri()).port if rospy.core.is_initialized() \
                else None
            self._launch = SimLaunch(world, opts.lockstep_period, bound, opts.plugins)
            uri = self._launch.uri
        self._wait_for_master(uri)
        if rospy.core.is_initialized():
            if rosgraph.get_master_uri() != uri:
                msg = (f"expected the master this process's rospy already uses "
                       f"({rosgraph.get_master_uri()}), got {uri} (rospy allows one per process)")
                raise SimulatorError(msg, where="ros_options", field="master_uri")
        else:
            os.environ["ROS_MASTER_URI"] = uri
            rospy.init_node("ros_backend", anonymous=True, disable_signals=True)
        try:
            rospy.wait_for_service("/gazebo/unpause_physics", timeout=self._startup_wait())
        except rospy.ROSException as err:
            msg = f"expected /gazebo/unpause_physics on {uri}, got none"
            raise self._error(msg) from err
        latest = self._latest
        sub = [("/front/scan", conv.NumpyLaserScan, "scan"),
               ("/odometry/filtered", Odometry, "odom"), ("/collision", Bool, "collision"),
               ("/collision_count", UInt32, "count")]
        self._subs = [rospy.Subscriber(topic, kind, latest.callback(key), queue_size=50,
                                       tcp_nodelay=True) for topic, kind, key in sub]
        # The ground truth (pose_source) and the moving obstacles' states (issue 15), then the
        # contact kind, from our sim node.
        self._dyn_subs = [rospy.Subscriber(topic, kind, latest.callback(key), queue_size=50,
                                           tcp_nodelay=True)
                          for topic, kind, key in ((ros_names.MODEL_STATES, msgs.ModelStates,
                                                    "models"),
                                                   (ros_names.COLLISION_DYNAMIC, Bool,
                                                    "dynamic"))]
        self._cmd_pub = rospy.Publisher("/cmd_vel", Twist, queue_size=1, tcp_nodelay=True)
        self._pause = rospy.ServiceProxy("/gazebo/pause_physics", Empty, persistent=True)
        self._unpause = rospy.ServiceProxy("/gazebo/unpause_physics", Empty, persistent=True)
        self._set_state = rospy.ServiceProxy("/gazebo/set_model_state", msgs.SetModelState)
        self._get_state = rospy.ServiceProxy("/gazebo/get_model_state", msgs.GetModelState)
        node = opts.node.rstrip("/")
        topics = self._master("get_published_topics", rospy.get_published_topics)
        self._has_count = any(t == "/collision_count" for t, _ in topics)
        self._has_dynamic = any(t == ros_names.COLLISION_DYNAMIC for t, _ in topics)
        self._needs_models = self._has_dynamic or opts.pose_source == "model_states"
        self._self_pausing = self._master(f"{node}/realtime", rospy.get_param,
                                          f"{node}/realtime", True) is False
        self._node_period = self._master(f"{node}/lockstep_period", rospy.get_param,
                                         f"{node}/lockstep_period", None)
        self._wait_for_subscribers()
        self._connected = True

    def _wait_for_master(self, uri: str) -> None:
        end = time.monotonic() + self._startup_wait()
        pause = threading.Event()
        while not master_up(uri):
            if time.monotonic() > end or self._launch_died():
                msg = f"expected a ROS master at {uri}, got none"
                raise self._error(msg)
            pause.wait(0.1)  # polling a process we started; nothing to wait on instead

    def _startup_wait(self) -> float:
        return self.options.startup_timeout_s if self._launch else self.options.timeout_s

    def _wait_for_subscribers(self) -> None:
        """Both directions must be connected before the first teleport/step publishes."""
        subs = self._subs if self._has_count else self._subs[:2]  # Gazebo: /collision on contact
        subs = subs + (self._dyn_subs[:1] if self._needs_models else []) + (
            self._dyn_subs[1:] if self._has_dynamic else [])

        def ready() -> bool:
            return (self._cmd_pub.get_num_connections() > 0
                    and all(sub.get_num_connections() > 0 for sub in subs))
        self._wait(ready, "expected the sim node to connect /cmd_vel, /front/scan and "
                   "/odometry/filtered", self._startup_wait())

    # -- Backend protocol -----------------------------------------------------------------
    def load_world(self, world: str) -> World:
        """Connect on first use; ask the sim node to load ``world`` if it runs another one."""
        path = resolve_world(world)
        plugins = _resolved(self.options.plugins)
        if path not in self._worlds:
            self._worlds[path] = load_world(path, plugins=plugins or None)
        if not self._connected:
            self._connect(path)
        node = self.options.node.rstrip("/")
        running = self._master(f"{node}/world_path", rospy.get_param, f"{node}/world_path", None)
        theirs = str(self._master(f"{node}/plugins", rospy.get_param, f"{node}/plugins", ""))
        if running is not None and (Path(running) != path or _resolved(theirs) != plugins):
            self._master(f"{node}/world", rospy.set_param, f"{node}/world", str(path))
            self._master(f"{node}/plugins", rospy.set_param, f"{node}/plugins", plugins)
            answer = self._call(rospy.ServiceProxy(f"{node}/load_world", Trigger), "load_world",
                                timeout=max(self.options.timeout_s, self._startup_wait()))
            if not answer.success:
                msg = f"expected the sim node to load it, got '{answer.message}'"
                raise SimulatorError(msg, where=str(path), field="load_world")
        self._world = self._worlds[path]
        return self._worlds[path]

    def reset(self, start: Pose2D, scenario: Scenario | None = None) -> Transition:
        """Pause, teleport with /gazebo/set_model_state and wait for the teleport's state.

        The scenario goes first, as JSON in the sim node's ``~scenario`` parameter ("" for
        none), which the node applies when the robot is teleported (Gazebo ignores it).
        """
        self._require_connected()
        self._call(self._pause, "pause_physics")
        node = self.options.node.rstrip("/")
        text = "" if scenario is None or scenario.empty else scenario.to_json()
        self._master(f"{node}/scenario", rospy.set_param, f"{node}/scenario", text)
        imp = None if scenario is None else scenario.imperfections
        self._drift = imp is not None and imp.odometry_drifts
        self._jitter = 0.0 if imp is None else imp.timing.jitter
        mark = self._latest.mark()
        state = msgs.ModelState(self.options.model_name, conv.pose_msg(start), Twist(), "world")
        answer = self._call(self._set_state, "set_model_state", state)
        if not answer.success:
            msg = f"set_model_state: expected success, got '{answer.status_message}'"
            raise self._error(msg)
        scan, odom = self._wait_state(mark, None, "a teleport's state")
        self._odom_frame = conv.OdomFrame.seen_at(start, conv.pose2d_from_msg(odom.pose.pose))
        self._reset_ns = self._stamp_ns = conv.stamp_ns(scan.header.stamp)
        self._prev_collided, self._edge_count = False, 0
        self._prev_count, self._dyn_count = 0, 0
        self._scenario = scenario
        return Transition(self._ranges(scan), self._truth(odom), False, 0, 0.0,
                          odometry=self._odometry(odom))

    def step(self, v: float, w: float, dt: float) -> Transition:
        """Publish the command, unpause and wait for the state ``dt`` later (module docstring)."""
        self._require_connected()
        if self._self_pausing and self._node_period is not None and \
                abs(self._node_period - dt) > 1e-9:
            msg = (f"expected the lock-step sim node's ~lockstep_period ({self._node_period} s), "
                   f"got {dt} (start the node with _lockstep_period:={dt})")
            raise SimulatorError(msg, where="ros backend", field="time_step")
        mark = self._latest.mark()
        self._cmd_pub.publish(conv.twist_msg(v, w))  # before unpausing: the period consumes it
        self._call(self._unpause, "unpause_physics")
        # A jittered period (imperfections) may end up to ``jitter * dt`` early.
        target = self._stamp_ns + round(dt * (1.0 - self._jitter) * 1e9)
        scan, odom = self._wait_state(mark, target, f"the state at t={target * 1e-9:.3f} s")
        if not self._self_pausing:
            self._call(self._pause, "pause_physics")
        with self._latest.cv:
            collided, count = self._latest.collided_since_mark, self._latest.count
            dynamic = self._latest.dynamic
        if dynamic:  # the new contact events were with a moving obstacle
            self._dyn_count += max(0, count - self._prev_count)
        self._prev_count = count
        self._edge_count += collided and not self._prev_collided
        self._prev_collided = collided
        self._stamp_ns = conv.stamp_ns(scan.header.stamp)
        return Transition(self._ranges(scan), self._truth(odom), collided,
                          count if self._has_count else self._edge_count,
                          (self._stamp_ns - self._reset_ns) * 1e-9,
                          odometry=self._odometry(odom), dynamic_collision=dynamic,
                          dynamic_collision_count=self._dyn_count)

    def dynamic_states(self) -> list[ObstacleState]:
        """The moving obstacles now, from /gazebo/model_states ([] without any)."""
        shapes = {o.name: o for o in (*self._world.actors, *(
            () if self._scenario is None else self._scenario.dynamic_obstacles))} \
            if self._world is not None else {}
        with self._latest.cv:
            models = self._latest.models
        if not shapes or models is None:
            return []
        return dynamic_ros.obstacle_states(models, shapes)

    def close(self) -> None:
        """Stop listening; a node this backend launched is shut down (SIGINT, then SIGKILL)."""
        for sub in [*getattr(self, "_subs", []), *getattr(self, "_dyn_subs", [])]:
            sub.unregister()
        for proxy in (getattr(self, "_pause", None), getattr(self, "_unpause", None)):
            if proxy is not None:
                proxy.close()
        if hasattr(self, "_cmd_pub"):
            self._cmd_pub.unregister()
        self._connected = False
        launch, self._launch = self._launch, None
        if launch is not None:
            launch.stop()

    # -- helpers --------------------------------------------------------------------------
    def _wait_state(self, mark: dict[str, int], target_ns: int | None, what: str) -> tuple[Any,
                                                                                         Any]:
        latest = self._latest
        self._wait(lambda: not self._missing(mark, target_ns),
                   f"expected {what} on /front/scan, /odometry/filtered and /collision",
                   self.options.timeout_s, lambda: self._missing(mark, target_ns))
        with latest.cv:
            return latest.scan, latest.odom

    def _missing(self, mark: dict[str, int], target_ns: int | None) -> list[str]:
        """What the state since ``mark`` still lacks (lock held): topics, or a late stamp."""
        latest = self._latest
        needed = ["scan", "odom"] + (["collision", "count"] if self._has_count else []) + (
            ["models"] if self._needs_models else []) + (
            ["dynamic"] if self._has_dynamic else [])
        missing = [_TOPICS[k] for k in needed if latest.arrivals[k] <= mark[k]]
        if missing or target_ns is None:
            return missing
        low = target_ns - _STAMP_TOLERANCE_NS
        return [f"{_TOPICS[k]} stamped {conv.stamp_ns(msg.header.stamp) * 1e-9:.3f} s"
                for k, msg in (("scan", latest.scan), ("odom", latest.odom))
                if conv.stamp_ns(msg.header.stamp) < low]

    def _wait(self, predicate: Callable[[], bool], what: str, timeout: float,
              lacking: Callable[[], list[str]] | None = None) -> None:
        """Wait on the subscribers' condition in short slices, so a dead launch fails fast.

        ``lacking`` names what had not come at the deadline, for the error message.
        """
        end = time.monotonic() + timeout
        with self._latest.cv:
            while not predicate():
                left = end - time.monotonic()
                if left <= 0 or self._launch_died():
                    still = lacking() if lacking is not None else []
                    got = f"still no {', '.join(still)}" if still else "got nothing"
                    msg = f"{what}, {got} within {timeout:g} s"
                    raise self._error(msg)
                self._latest.cv.wait(timeout=min(left, 0.1))

    def _call(self, proxy: rospy.ServiceProxy, name: str, *args: Any,
              timeout: float | None = None) -> Any:
        """Call a service with a deadline (``timeout_s``); rospy's own call has none.

        The call runs in a daemon thread; the caller waits on it in short slices. A node that is
        hung (SIGSTOP, a deadlock) or gone raises SimulatorError naming the service within the
        deadline; a persistent proxy is closed so that its blocked read ends and the next call
        reconnects.
        """
        service = getattr(proxy, "resolved_name", None) or name
        return self._bounded(proxy, service, args, timeout,
                             on_timeout=proxy.close if getattr(proxy, "persistent", False)
                             else None)

    def _master(self, what: str, func: Callable[..., Any], *args: Any) -> Any:
        """A parameter-server or master query with the same deadline (XML-RPC has none)."""
        return self._bounded(func, f"ROS master ({what})", args, None)

    def _bounded(self, func: Callable[..., Any], service: str, args: tuple[Any, ...],
                 timeout: float | None, on_timeout: Callable[[], None] | None = None) -> Any:
        limit = self.options.timeout_s if timeout is None else timeout
        outcome: dict[str, Any] = {}
        done = threading.Event()

        def call() -> None:
            try:
                outcome["answer"] = func(*args)
            except BaseException as err:  # handed to the caller's thread below
                outcome["error"] = err
            finally:
                done.set()

        threading.Thread(target=call, name=f"ros call {service}", daemon=True).start()
        end = time.monotonic() + limit
        while not done.wait(min(0.1, max(end - time.monotonic(), 0.0))):
            if time.monotonic() >= end or self._launch_died():
                if on_timeout is not None:
                    on_timeout()
                msg = (f"{service}: expected an answer within {limit:g} s, got none (is the "
                       "node hung or gone?)")
                raise self._error(msg)
        err = outcome.get("error")
        if isinstance(err, rospy.ServiceException | rospy.ROSException | OSError):
            msg = f"{service}: expected an answer, got {err}"
            raise self._error(msg) from err
        if err is not None:
            raise err
        return outcome["answer"]

    def _error(self, message: str) -> SimulatorError:
        if self._launch_died():
            message += f" ({self._launch.exit_report()})"  # type: ignore[union-attr]
        return SimulatorError(message, where="ros backend", field=self.options.node)

    def _launch_died(self) -> bool:
        return self._launch is not None and not self._launch.alive

    def _require_connected(self) -> None:
        if not self._connected:
            msg = "expected load_world() before reset()/step(), got no connection"
            raise SimulatorError(msg, where="ros backend", field="load_world")

    def _truth(self, odom: Any) -> Pose2D:
        """The ground truth from ``pose_source`` (see the module docstring).

        With imperfections that drift the odometry, /odometry/filtered is the robot's belief, so
        the "odometry" source then asks /gazebo/get_model_state.
        """
        source = self.options.pose_source
        if source == "model_states":
            return self._model_states_pose()
        if source == "model_state" or self._drift:
            return self._model_state_pose()
        return self._odom_frame.to_world(conv.pose2d_from_msg(odom.pose.pose))

    def _odometry(self, odom: Any) -> Pose2D | None:
        """The drifting odometry in the world frame, as the in-process backend gives it."""
        if not self._drift:
            return None
        return self._odom_frame.to_world(conv.pose2d_from_msg(odom.pose.pose))

    def _model_states_pose(self) -> Pose2D:
        with self._latest.cv:
            models = self._latest.models
        name = self.options.model_name
        if models is None or name not in models.name:
            listed = None if models is None else list(models.name)
            msg = f"/gazebo/model_states: expected the model [{name}], got {listed}"
            raise self._error(msg)
        return conv.pose2d_from_msg(models.pose[models.name.index(name)])

    def _model_state_pose(self) -> Pose2D:
        request = msgs.GetModelStateRequest(self.options.model_name, "world")
        answer = self._call(self._get_state, "get_model_state", request)
        if not answer.success:
            msg = f"get_model_state: expected success, got '{answer.status_message}'"
            raise self._error(msg)
        return conv.pose2d_from_msg(answer.pose)

    @staticmethod
    def _ranges(scan: Any) -> Any:
        return scan.ranges.astype("float32", copy=True)
