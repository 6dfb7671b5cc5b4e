"""Simulator values <-> ROS messages: the thin adapter between ``sim/`` and the nodes.

Frames and units follow REP 103/105 and the Jackal's Gazebo model: ``odom`` -> ``base_link``
(odometry and TF), ``base_link`` -> ``front_laser`` (static), metres, radians, seconds. Stamps are
whole nanoseconds (``round(t * 1e9)``; ``rospy.Time.from_sec`` truncates, so 0.4 s would read
0.399999999 s). Scans are received as ``rospy.numpy_msg`` (720 ranges as one float32 buffer) but
published as plain lists: numpy_msg's serializer calls ``ndarray.tostring``, gone in numpy 2.
"""

from __future__ import annotations

import math

import numpy as np
import rospy
from geometry_msgs.msg import Point32, PolygonStamped, Pose, Quaternion, TransformStamped, Twist
from nav_msgs.msg import Odometry
from rospy.numpy_msg import numpy_msg
from sensor_msgs.msg import LaserScan
from visualization_msgs.msg import Marker, MarkerArray

from ros_jackal_ext import ros_names
from ros_jackal_ext.sim.geometry import Box, Pose2D, World
from ros_jackal_ext.sim.kinematics import JackalConfig
from ros_jackal_ext.sim.lidar import LidarConfig

__all__ = ["NumpyLaserScan", "footprint", "laser_transform", "odom_transform", "odometry_message",
           "pose2d_from_msg", "pose_msg", "quaternion_from_yaw", "scan_message", "stamp",
           "stamp_ns", "twist_command", "twist_msg", "world_markers", "yaw_from_quaternion"]

NumpyLaserScan = numpy_msg(LaserScan)


def stamp(t: float) -> rospy.Time:
    """Simulated seconds -> a rospy.Time rounded to the nearest nanosecond."""
    ns = round(t * 1e9)
    return rospy.Time(ns // 1_000_000_000, ns % 1_000_000_000)


def stamp_ns(time: rospy.Time) -> int:
    """A rospy.Time (or Duration) as integer nanoseconds, for exact comparisons."""
    return int(time.secs) * 1_000_000_000 + int(time.nsecs)


def quaternion_from_yaw(yaw: float) -> Quaternion:
    """The rotation about z by ``yaw`` radians (planar robot: roll = pitch = 0)."""
    return Quaternion(0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw))


def yaw_from_quaternion(q: Quaternion) -> float:
    """Yaw of a quaternion (roll and pitch are ignored: the world is flat)."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def pose_msg(pose: Pose2D) -> Pose:
    """A planar pose as a geometry_msgs Pose (z = 0)."""
    out = Pose()
    out.position.x, out.position.y = pose.x, pose.y
    out.orientation = quaternion_from_yaw(pose.yaw)
    return out


def pose2d_from_msg(pose: Pose) -> Pose2D:
    """A geometry_msgs Pose projected onto the plane: x, y and yaw."""
    return Pose2D(float(pose.position.x), float(pose.position.y),
                  yaw_from_quaternion(pose.orientation))


def twist_msg(v: float, w: float) -> Twist:
    """A planar twist: linear.x = v (m/s), angular.z = w (rad/s)."""
    out = Twist()
    out.linear.x, out.angular.z = float(v), float(w)
    return out


def twist_command(msg: Twist) -> tuple[float, float]:
    """The (v, w) a diff-drive controller takes from a Twist: linear.x and angular.z."""
    return float(msg.linear.x), float(msg.angular.z)


def scan_message(ranges: np.ndarray, lidar: LidarConfig, t: float, scan_time: float) -> LaserScan:
    """A LaserScan with the sensor's true geometry; ``scan_time`` is the publishing period (s)."""
    msg = LaserScan()
    msg.header.stamp = stamp(t)
    msg.header.frame_id = lidar.frame_id
    msg.angle_min, msg.angle_max = lidar.angle_min, lidar.angle_max
    msg.angle_increment = lidar.angle_increment
    msg.time_increment = 0.0  # the simulated sweep is instantaneous
    msg.scan_time = scan_time
    msg.range_min, msg.range_max = lidar.range_min, lidar.range_max
    msg.ranges = np.asarray(ranges, dtype=np.float32).tolist()  # float32 -> float is exact
    return msg


def odometry_message(pose: Pose2D, velocity: tuple[float, float], t: float) -> Odometry:
    """Odometry odom -> base_link: ground-truth pose, twist in base_link (REP 105)."""
    msg = Odometry()
    msg.header.stamp = stamp(t)
    msg.header.frame_id = ros_names.ODOM_FRAME
    msg.child_frame_id = ros_names.BASE_FRAME
    msg.pose.pose = pose_msg(pose)
    msg.twist.twist = twist_msg(*velocity)
    return msg


def odom_transform(pose: Pose2D, t: float) -> TransformStamped:
    """The odom -> base_link TF at simulated time ``t``."""
    msg = TransformStamped()
    msg.header.stamp = stamp(t)
    msg.header.frame_id = ros_names.ODOM_FRAME
    msg.child_frame_id = ros_names.BASE_FRAME
    msg.transform.translation.x, msg.transform.translation.y = pose.x, pose.y
    msg.transform.rotation = quaternion_from_yaw(pose.yaw)
    return msg


def laser_transform(lidar: LidarConfig, t: float) -> TransformStamped:
    """The static base_link -> front_laser mount."""
    msg = TransformStamped()
    msg.header.stamp = stamp(t)
    msg.header.frame_id = ros_names.BASE_FRAME
    msg.child_frame_id = lidar.frame_id
    msg.transform.translation.x, msg.transform.translation.y = lidar.mount_x, lidar.mount_y
    msg.transform.rotation.w = 1.0
    return msg


def world_markers(world: World, t: float) -> MarkerArray:
    """The obstacles as RViz markers in the odom (= world) frame; the first clears old ones."""
    out = MarkerArray()
    clear = Marker()
    clear.action = Marker.DELETEALL
    out.markers.append(clear)
    for index, shape in enumerate(world.shapes):
        marker = Marker()
        marker.header.stamp = stamp(t)
        marker.header.frame_id = ros_names.ODOM_FRAME
        marker.ns, marker.id, marker.action = "obstacles", index, Marker.ADD
        if isinstance(shape, Box):
            marker.type = Marker.CUBE
            marker.pose = pose_msg(Pose2D(shape.x, shape.y, shape.yaw))
            marker.scale.x, marker.scale.y, marker.scale.z = shape.size_x, shape.size_y, \
                shape.size_z
        else:
            marker.type = Marker.CYLINDER
            marker.pose = pose_msg(Pose2D(shape.x, shape.y, 0.0))
            marker.scale.x = marker.scale.y = 2.0 * shape.radius
            marker.scale.z = shape.length
        marker.pose.position.z = shape.z
        marker.color.r, marker.color.g, marker.color.b, marker.color.a = 0.55, 0.55, 0.6, 1.0
        out.markers.append(marker)
    return out


def footprint(robot: JackalConfig, t: float) -> PolygonStamped:
    """The collision footprint (the simulator's oriented rectangle) in base_link."""
    msg = PolygonStamped()
    msg.header.stamp = stamp(t)
    msg.header.frame_id = ros_names.BASE_FRAME
    hx, hy = robot.half_length, robot.half_width
    msg.polygon.points = [Point32(x, y, 0.0) for x, y in ((hx, hy), (-hx, hy), (-hx, -hy),
                                                          (hx, -hy))]
    return msg
