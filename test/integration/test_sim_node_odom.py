"""The sim node's odometry as a Jackal in Gazebo has it, and a node that survives bad requests.

The BARN Challenge's sequence: jackal_helper's gazebo_launch.launch spawns at (0, 0, 0), run.py
teleports with /gazebo/set_model_state to (-2.25, 3, 1.57) and sends the goal (0, 10) in odom,
which is meant as the world point (-2.25, 13) (docs/deploy.md, "Frames").
"""

from __future__ import annotations

import math
import threading

import pytest
import rospy
import tf2_ros
from geometry_msgs.msg import Pose, Quaternion, Twist
from nav_msgs.msg import Odometry
from rosutil import service_pid, wait_for_service, wait_until

from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.ros import msgs
from ros_jackal_ext.sim.geometry import Pose2D

pytestmark = pytest.mark.ros
BARN_START = Pose2D(-2.25, 3.0, 1.57)


@pytest.fixture(scope="module")
def node(launch):
    launch("sim.launch", world="barn/world_0")  # spawned at (0, 0, 0), as BARN spawns
    wait_for_service("/gazebo/set_model_state")
    return service_pid("/gazebo/set_model_state")


class LatestOdometry:
    """The latest /odometry/filtered."""

    def __init__(self) -> None:
        self.msg: Odometry | None = None
        self._sub = rospy.Subscriber("/odometry/filtered", Odometry, self._store, queue_size=1)

    def _store(self, msg: Odometry) -> None:
        self.msg = msg

    def pose(self) -> Pose2D:
        assert wait_until(lambda: self.msg is not None, 20.0)
        return conv.pose2d_from_msg(self.msg.pose.pose)

    def after(self, stamp: rospy.Time) -> Pose2D:
        """The first odometry stamped after ``stamp`` (sim time)."""
        assert wait_until(lambda: self.msg is not None and self.msg.header.stamp > stamp, 20.0)
        return conv.pose2d_from_msg(self.msg.pose.pose)


def model_state() -> msgs.GetModelState._response_class:
    answer = rospy.ServiceProxy("/gazebo/get_model_state", msgs.GetModelState)("jackal", "world")
    assert answer.success
    return answer


def set_state(pose: Pose) -> msgs.SetModelState._response_class:
    state = msgs.ModelState("jackal", pose, Twist(), "world")
    return rospy.ServiceProxy("/gazebo/set_model_state", msgs.SetModelState)(state)


def test_odometry_starts_at_the_spawn_and_ignores_the_teleport(node):
    odom = LatestOdometry()
    assert odom.pose() == pytest.approx((0.0, 0.0, 0.0), abs=1e-9)
    assert set_state(conv.pose_msg(BARN_START)).success
    stamp = model_state().header.stamp
    # The wheels felt nothing: odom's position stays; the heading is the IMU's, the world's.
    assert tuple(odom.after(stamp)) == pytest.approx((0.0, 0.0, 1.57), abs=1e-9)
    buffer = tf2_ros.Buffer()
    listener = tf2_ros.TransformListener(buffer)
    assert wait_until(lambda: buffer.can_transform("world", "odom", rospy.Time(0)), 20.0)
    shift = buffer.lookup_transform("world", "odom", rospy.Time(0)).transform
    goal = (0.0 + shift.translation.x, 10.0 + shift.translation.y)
    assert goal == pytest.approx((-2.25, 13.0), abs=1e-9)  # the BARN goal, in the world
    assert shift.rotation.w == pytest.approx(1.0)  # odom's axes are the world's
    del listener


def test_driving_moves_odometry_and_world_pose_alike(node):
    odom = LatestOdometry()
    before = model_state()
    start_odom = odom.after(before.header.stamp)
    pub = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
    assert wait_until(lambda: pub.get_num_connections() > 0, 10.0)
    pub.publish(conv.twist_msg(0.5, 0.0))  # one command: 0.25 s of motion, then it brakes
    assert wait_until(lambda: model_state().pose.position.y > before.pose.position.y + 0.05,
                      10.0)
    assert wait_until(lambda: model_state().twist.linear.y == 0.0, 10.0)
    after = model_state()
    end_odom = odom.after(after.header.stamp)
    pub.unregister()
    moved = (after.pose.position.x - before.pose.position.x,
             after.pose.position.y - before.pose.position.y)
    assert moved[1] > 0.05  # along the world's +y, where the robot faces
    assert (end_odom.x - start_odom.x, end_odom.y - start_odom.y) == pytest.approx(moved,
                                                                                   abs=1e-9)


def test_a_non_finite_command_stops_the_robot_and_the_node_lives(node):
    pub = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
    assert wait_until(lambda: pub.get_num_connections() > 0, 10.0)
    command = [conv.twist_msg(0.3, 0.0)]
    stop = threading.Event()

    def stream() -> None:  # 20 Hz, as a controller would send
        while not stop.wait(0.05):
            pub.publish(command[0])
    sender = threading.Thread(target=stream, daemon=True)
    sender.start()
    try:
        assert wait_until(lambda: model_state().twist.linear.y > 0.1, 10.0)
        for bad in (math.nan, math.inf):
            command[0] = conv.twist_msg(bad, 0.0)
            assert wait_until(lambda: model_state().twist.linear.y == 0.0, 10.0)
            command[0] = conv.twist_msg(0.3, 0.0)
            assert wait_until(lambda: model_state().twist.linear.y > 0.1, 10.0)
        nan_turn = conv.twist_msg(0.3, 0.0)
        nan_turn.angular.z = math.nan  # any component
        command[0] = nan_turn
        assert wait_until(lambda: model_state().twist.linear.y == 0.0, 10.0)
    finally:
        stop.set()
        sender.join()
        pub.unregister()
    assert service_pid("/gazebo/set_model_state") == node  # the same node, still serving


def _pose(x: float, y: float, q: tuple[float, float, float, float]) -> Pose:
    pose = Pose()
    pose.position.x, pose.position.y = x, y
    pose.orientation = Quaternion(*q)
    return pose


@pytest.mark.parametrize(("pose", "field"), [
    (_pose(1e300, 1e300, (0.0, 0.0, 0.0, 1.0)), "pose.position.x"),
    (_pose(math.nan, 3.0, (0.0, 0.0, 0.0, 1.0)), "pose.position.x"),
    (_pose(-2.0, 20_000.0, (0.0, 0.0, 0.0, 1.0)), "pose.position.y"),
    (_pose(-2.0, 3.0, (0.0, 0.0, 0.0, 0.0)), "pose.orientation"),
    (_pose(-2.0, 3.0, (0.0, 0.0, 1.0, 1.0)), "pose.orientation"),
    (_pose(-2.0, 3.0, (0.0, 0.0, math.nan, 1.0)), "pose.orientation"),
])
def test_an_absurd_teleport_is_refused_naming_the_field(node, pose, field):
    before = model_state().pose
    answer = set_state(pose)
    assert not answer.success
    assert field in answer.status_message
    assert model_state().pose == before  # nothing moved
