"""Simulator values <-> ROS messages: the thin adapter between ``sim/`` and the nodes.

Frames and units follow REP 103/105 and the Jackal's Gazebo model: ``odom`` -> ``base_link``
(odometry and TF), ``base_link`` -> ``front_laser`` (static), metres, radians, seconds. ``odom``
is not the world: it lies where a simulated Jackal's EKF puts it (:class:`OdomFrame`), and the
sim node hangs Gazebo's ``world`` (obstacles, ground truth) below it as ``odom`` -> ``world``,
a leaf, so that a localisation's ``map`` -> ``odom`` gives no frame two parents. Stamps are
whole nanoseconds (``round(t * 1e9)``; ``rospy.Time.from_sec`` truncates, so 0.4 s would read
0.399999999 s). Scans are received as ``rospy.numpy_msg`` (720 ranges as one float32 buffer) but
published as plain lists: numpy_msg's serializer calls ``ndarray.tostring``, gone in numpy 2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import rospy
from geometry_msgs.msg import Point32, PolygonStamped, Pose, Quaternion, TransformStamped, Twist
from nav_msgs.msg import Odometry
from rospy.numpy_msg import numpy_msg
from sensor_msgs.msg import LaserScan
from visualization_msgs.msg import Marker, MarkerArray

from ros_jackal_ext import ros_names
from ros_jackal_ext.errors import RosJackalExtError
from ros_jackal_ext.sim.geometry import Box, Pose2D, World
from ros_jackal_ext.sim.kinematics import JackalConfig
from ros_jackal_ext.sim.lidar import LidarConfig
from ros_jackal_ext.sim.sdf import MAX_EXTENT_M

__all__ = ["UNIT_TOLERANCE", "WORLD_FRAME", "NumpyLaserScan", "OdomFrame", "footprint",
           "laser_transform", "odom_transform", "odometry_message", "pose2d_from_msg",
           "pose_msg", "quaternion_from_yaw", "requested_pose", "scan_message", "stamp",
           "stamp_ns", "twist_command", "twist_is_finite", "twist_msg", "world_markers",
           "world_transform", "yaw_from_quaternion"]

NumpyLaserScan = numpy_msg(LaserScan)
WORLD_FRAME = "world"
"""Gazebo's inertial frame: /gazebo/get_model_state, /gazebo/model_states, the obstacles."""
UNIT_TOLERANCE = 1e-2
"""Largest accepted | |q| - 1 | of a requested orientation: hand-typed 0.707s pass, (0, 0, 1, 1)
does not. An accepted one is normalised before its yaw is read."""


@dataclass
class OdomFrame:
    """Where ``odom`` lies in the world, as on a Jackal in Gazebo (docs/deploy.md, "Frames").

    jackal_control's EKF (robot_localization.yaml) integrates the wheel velocities from zero and
    takes roll, pitch and yaw from the IMU, which Gazebo's hector plugin measures against the
    world. So ``odom`` is the world shifted, never turned: its origin is where the robot started
    (:meth:`start`), and a teleport, which the wheels do not feel, leaves the odometry's position
    where it was while its heading jumps with the IMU (:meth:`teleport`). The BARN Challenge
    relies on both: it spawns at (0, 0, 0), teleports to (-2.25, 3, 1.57) and sends the goal
    (0, 10) in ``odom``, the world point (-2.25, 13).
    """

    origin_x: float = 0.0
    origin_y: float = 0.0

    @classmethod
    def seen_at(cls, world: Pose2D, odom: Pose2D) -> OdomFrame:
        """The frame in which a robot at ``world`` reads ``odom`` (a client's teleport)."""
        return cls(world.x - odom.x, world.y - odom.y)

    def start(self, pose: Pose2D) -> None:
        """The odometry starts at ``pose`` (world): odom's origin is there, axes the world's."""
        self.origin_x, self.origin_y = pose.x, pose.y

    def teleport(self, before: Pose2D, after: Pose2D) -> None:
        """The robot's world odometry jumped from ``before`` to ``after``, its odom one not."""
        self.origin_x += after.x - before.x
        self.origin_y += after.y - before.y

    def to_odom(self, pose: Pose2D) -> Pose2D:
        """A world pose (the robot's odometry) in ``odom``."""
        return Pose2D(pose.x - self.origin_x, pose.y - self.origin_y, pose.yaw)

    def to_world(self, pose: Pose2D) -> Pose2D:
        """A pose in ``odom`` in the world (up to rounding, the inverse of :meth:`to_odom`)."""
        return Pose2D(pose.x + self.origin_x, pose.y + self.origin_y, pose.yaw)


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


def twist_is_finite(msg: Twist) -> bool:
    """Every component of the Twist is finite (a NaN anywhere is a broken sender)."""
    return all(math.isfinite(getattr(vec, axis)) for vec in (msg.linear, msg.angular)
               for axis in "xyz")


def requested_pose(pose: Pose, where: str) -> Pose2D:
    """A pose a client asks for (``/gazebo/set_model_state``) as a Pose2D, once it is one.

    Raises:
        RosJackalExtError: naming the field: a coordinate that is not finite or lies beyond
            the +-MAX_EXTENT_M that world files may use, or an orientation that is no rotation
            (non-finite, zero, or off unit length by more than UNIT_TOLERANCE).
    """
    for axis in "xyz":
        value = float(getattr(pose.position, axis))
        if not (math.isfinite(value) and abs(value) <= MAX_EXTENT_M):
            msg = f"expected a finite coordinate within +-{MAX_EXTENT_M:g} m, got {value!r}"
            raise RosJackalExtError(msg, where=where, field=f"pose.position.{axis}")
    q = pose.orientation
    parts = [float(q.x), float(q.y), float(q.z), float(q.w)]
    norm = math.sqrt(sum(v * v for v in parts))
    if not (math.isfinite(norm) and abs(norm - 1.0) <= UNIT_TOLERANCE):
        msg = (f"expected a unit quaternion (|q| within {UNIT_TOLERANCE:g} of 1), got "
               f"({', '.join(f'{v:g}' for v in parts)})")
        raise RosJackalExtError(msg, where=where, field="pose.orientation")
    if abs(norm - 1.0) > 1e-12:  # a unit quaternion keeps its bits: episodes stay the same
        q = Quaternion(*(v / norm for v in parts))
    return Pose2D(float(pose.position.x), float(pose.position.y), yaw_from_quaternion(q))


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


def _planar_transform(parent: str, child: str, pose: Pose2D, t: float) -> TransformStamped:
    """The TF parent -> child: ``child``'s planar pose in ``parent`` at simulated time ``t``."""
    msg = TransformStamped()
    msg.header.stamp = stamp(t)
    msg.header.frame_id = parent
    msg.child_frame_id = child
    msg.transform.translation.x, msg.transform.translation.y = pose.x, pose.y
    msg.transform.rotation = quaternion_from_yaw(pose.yaw)
    return msg


def odom_transform(pose: Pose2D, t: float) -> TransformStamped:
    """The odom -> base_link TF at simulated time ``t``."""
    return _planar_transform(ros_names.ODOM_FRAME, ros_names.BASE_FRAME, pose, t)


def world_transform(frame: OdomFrame, t: float) -> TransformStamped:
    """The odom -> world TF: where Gazebo's world lies in ``frame`` (see the module docstring)."""
    return _planar_transform(ros_names.ODOM_FRAME, WORLD_FRAME,
                             Pose2D(-frame.origin_x, -frame.origin_y, 0.0), t)


def laser_transform(lidar: LidarConfig, t: float) -> TransformStamped:
    """The static base_link -> front_laser mount."""
    return _planar_transform(ros_names.BASE_FRAME, lidar.frame_id,
                             Pose2D(lidar.mount_x, lidar.mount_y, 0.0), t)


def world_markers(world: World, t: float) -> MarkerArray:
    """The obstacles as RViz markers in the world frame; the first clears old ones."""
    out = MarkerArray()
    clear = Marker()
    clear.action = Marker.DELETEALL
    out.markers.append(clear)
    for index, shape in enumerate(world.shapes):
        marker = Marker()
        marker.header.stamp = stamp(t)
        marker.header.frame_id = WORLD_FRAME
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
