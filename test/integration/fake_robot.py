"""The test as the robot of a policy node: a fixed scan and pose on wall time, and 2D Nav Goals.

It stands in for a Jackal's driver and localisation (``use_sim_time:=false``), so a policy node
test needs no simulator: what the node commands depends only on the scan, pose and goal given.
"""

from __future__ import annotations

import threading
from types import TracebackType

import numpy as np
import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rosutil import wait_until
from sensor_msgs.msg import LaserScan

from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.sim.geometry import Pose2D
from ros_jackal_ext.sim.lidar import LidarConfig


class FakeRobot:
    """Publishes ``ranges`` and ``pose`` every ``period`` s while entered; :meth:`send_goal`."""

    def __init__(self, ranges: np.ndarray, pose: Pose2D, period: float) -> None:
        self.ranges, self.pose, self.period = ranges, pose, period
        self.scan_pub = rospy.Publisher("/front/scan", LaserScan, queue_size=1)
        self.odom_pub = rospy.Publisher("/odometry/filtered", Odometry, queue_size=1)
        self.goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1,
                                        latch=True)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        while not self._stop.wait(self.period):
            self.odom_pub.publish(conv.odometry_message(self.pose, (0.0, 0.0), 0.0))
            self.scan_pub.publish(conv.scan_message(self.ranges, LidarConfig(), 0.0, self.period))

    def __enter__(self) -> FakeRobot:
        assert wait_until(lambda: self.scan_pub.get_num_connections() > 0
                          and self.odom_pub.get_num_connections() > 0, 30.0)
        self._thread.start()
        threading.Event().wait(0.5)  # the node has a scan and a pose before any goal
        return self

    def send_goal(self, goal: Pose2D) -> None:
        message = PoseStamped()
        message.header.frame_id = "odom"
        message.pose = conv.pose_msg(goal)
        self.goal_pub.publish(message)

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        self._stop.set()
        self._thread.join(timeout=5.0)
        for pub in (self.goal_pub, self.scan_pub, self.odom_pub):
            pub.unregister()  # a latched goal would reach the next module's policy node
