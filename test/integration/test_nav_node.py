"""nav.launch against the real-time sim node: the /move_base action as a move_base client sees it.

A hand-weighted "turn to the goal and drive" actor (goto_policy) with ``planner:=global`` on
world_3's open corner: goals succeed, a cancel and a new goal preempt, the planner's path is
published, a goal in another TF frame is brought into odom, and bad goals are answered with
ABORTED and a reason while the node keeps serving.
"""

from __future__ import annotations

import math
import threading

import pytest
import rospy
from geometry_msgs.msg import PoseStamped, TransformStamped
from goto_policy import write_goto_policy
from rosutil import wait_for_service, wait_until
from std_msgs.msg import String

from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.sim.geometry import Pose2D

actionlib = pytest.importorskip("actionlib")
move_base_msgs = pytest.importorskip("move_base_msgs.msg")
tf2_ros = pytest.importorskip("tf2_ros")
from actionlib_msgs.msg import GoalID, GoalStatus  # noqa: E402  (after the skip)
from nav_msgs.msg import Odometry, Path  # noqa: E402

pytestmark = pytest.mark.ros

START = Pose2D(0.0, 3.0, 0.0)


@pytest.fixture(scope="module")
def client(launch, tmp_path_factory):
    policy = write_goto_policy(tmp_path_factory.mktemp("policy") / "goto.safetensors")
    launch("sim.launch", world="world_3", x=START.x, y=START.y, yaw=START.yaw, realtime="true",
           rviz="false")
    launch("nav.launch", model=policy, planner="global")
    wait_for_service("/gazebo/get_model_state")
    action = actionlib.SimpleActionClient("/move_base", move_base_msgs.MoveBaseAction)
    assert action.wait_for_server(rospy.Duration(60.0))
    return action


@pytest.fixture(scope="module")
def spawn(client) -> Pose2D:
    """The robot's odometry before any goal: every goal is near it, in the open."""
    return _odom()


def _points(spawn: Pose2D) -> tuple[tuple[float, float], tuple[float, float]]:
    """Two points in world_3's open corner: the spawn and 1.9 m behind-left of it."""
    return (spawn.x, spawn.y), (spawn.x - 1.5, spawn.y + 1.2)


def _other(spawn: Pose2D) -> tuple[float, float]:
    """Of the two points, the one the robot is not at."""
    here, (p0, p1) = _odom(), _points(spawn)
    return p0 if math.dist((here.x, here.y), p1) < math.dist((here.x, here.y), p0) else p1


@pytest.fixture(scope="module")
def statuses(client):
    seen: list[str] = []
    rospy.Subscriber("/nav_node/status", String, lambda m: seen.append(m.data))
    assert wait_until(lambda: bool(seen), 30.0)
    return seen


def _goal(x: float, y: float, frame: str = "odom") -> object:
    goal = move_base_msgs.MoveBaseGoal()
    goal.target_pose.header.frame_id = frame
    goal.target_pose.pose = conv.pose_msg(Pose2D(x, y, 0.0))
    return goal


def _odom() -> Pose2D:
    """Where the robot is now, in odom (the sim's odometry)."""
    return conv.pose2d_from_msg(rospy.wait_for_message("/odometry/filtered", Odometry,
                                                       timeout=10.0).pose.pose)


def _ends(client, goal, timeout: float = 60.0) -> tuple[int, str]:
    client.send_goal(goal)
    assert client.wait_for_result(rospy.Duration(timeout))
    return client.get_state(), client.get_goal_status_text()


def test_a_goal_succeeds_within_the_radius_and_the_plan_is_published(client, spawn, statuses):
    plans: list[Path] = []
    feedback: list[object] = []
    rospy.Subscriber("/move_base/NavfnROS/plan", Path, plans.append)
    goal = _points(spawn)[1]
    client.send_goal(_goal(*goal), feedback_cb=feedback.append)
    assert client.wait_for_result(rospy.Duration(60.0))
    assert client.get_state() == GoalStatus.SUCCEEDED, client.get_goal_status_text()
    assert client.get_goal_status_text().startswith("reached")
    there = _odom()
    assert math.hypot(there.x - goal[0], there.y - goal[1]) < 0.6
    assert feedback
    assert feedback[-1].base_position.header.frame_id == "odom"
    assert plans
    assert plans[-1].header.frame_id == "odom"
    assert len(plans[-1].poses) > 2
    end = plans[-1].poses[-1].pose.position
    assert math.hypot(end.x - goal[0], end.y - goal[1]) < 0.15
    assert "reached" in statuses


def test_a_cancel_preempts_and_stops_the_robot(client, spawn):
    client.send_goal(_goal(*_other(spawn)))
    assert wait_until(lambda: client.get_state() == GoalStatus.ACTIVE, 10.0)
    threading.Event().wait(0.6)
    client.cancel_goal()
    assert client.wait_for_result(rospy.Duration(10.0))
    assert client.get_state() == GoalStatus.PREEMPTED
    assert client.get_goal_status_text() == "canceled by the client"


def test_a_new_goal_preempts_the_one_being_pursued(client, spawn):
    first = actionlib.SimpleActionClient("/move_base", move_base_msgs.MoveBaseAction)
    assert first.wait_for_server(rospy.Duration(10.0))
    target = _other(spawn)
    first.send_goal(_goal(*target))
    assert wait_until(lambda: first.get_state() == GoalStatus.ACTIVE, 10.0)
    state, _ = _ends(client, _goal(*target))  # the same point, as another client's goal
    assert first.get_state() == GoalStatus.PREEMPTED
    assert first.get_goal_status_text() == "preempted by a new goal"
    assert state == GoalStatus.SUCCEEDED


def test_a_goal_in_another_tf_frame_is_brought_into_odom(client, spawn):
    target = _other(spawn)
    broadcaster = tf2_ros.StaticTransformBroadcaster()
    tf = TransformStamped()
    tf.header.stamp = rospy.Time.now()
    tf.header.frame_id, tf.child_frame_id = "odom", "test_map"
    tf.transform.translation.x, tf.transform.translation.y = target[0] + 1.0, target[1]
    tf.transform.rotation = conv.quaternion_from_yaw(math.pi / 2)
    broadcaster.sendTransform(tf)
    # test_map is odom turned by 90 degrees with its origin 1 m beyond the target in x:
    # its point (0, 1) is the target
    state, text = _ends(client, _goal(0.0, 1.0, frame="test_map"))
    assert state == GoalStatus.SUCCEEDED, text
    there = _odom()
    assert math.hypot(there.x - target[0], there.y - target[1]) < 0.6


@pytest.mark.parametrize(("goal", "reason"), [
    (("nowhere", 1.0, 0.0), "goal frame 'nowhere': no transform to odom within 0.5 s"),
    (("odom", math.nan, 0.0), "goal (nan, 0.0) is not a finite point"),
    (("odom", 1.0, math.inf), "goal (1.0, inf) is not a finite point"),
])
def test_a_bad_goal_is_aborted_with_its_reason_and_the_node_keeps_serving(client, spawn,
                                                                         statuses, goal, reason):
    frame, x, y = goal
    state, text = _ends(client, _goal(x, y, frame=frame), timeout=10.0)
    assert (state, text) == (GoalStatus.ABORTED, reason)
    assert wait_until(lambda: statuses[-1:] == ["rejected"], 5.0), statuses
    state, text = _ends(client, _goal(*_other(spawn)))  # still serving: this one is driven to
    assert state == GoalStatus.SUCCEEDED, text


def test_a_cancel_with_no_goal_changes_nothing(client, spawn, statuses):
    cancel = rospy.Publisher("/move_base/cancel", GoalID, queue_size=1)
    assert wait_until(lambda: cancel.get_num_connections() > 0, 10.0)
    before = list(statuses)
    cancel.publish()  # an empty GoalID: cancel everything, and there is nothing
    threading.Event().wait(1.0)
    assert statuses == before
    state, text = _ends(client, _goal(*_other(spawn)))
    assert state == GoalStatus.SUCCEEDED, text
    cancel.unregister()


def test_a_simple_goal_still_drives(client, spawn, statuses):
    pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
    goal = PoseStamped()
    goal.header.frame_id = "odom"
    goal.pose = conv.pose_msg(Pose2D(*_other(spawn), 0.0))
    statuses.clear()
    pub.publish(goal)
    assert wait_until(lambda: statuses[-1:] == ["reached"], 60.0), statuses
    assert statuses == ["navigating", "reached"]
    pub.unregister()  # a latched goal would reach the next module's node
