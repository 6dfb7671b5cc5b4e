"""Moving obstacles over ROS: ``/gazebo/model_states``, RViz markers, and their way back.

The sim node publishes ``gazebo_msgs/ModelStates`` as gazebo_ros does (world frame, every model
by name: the robot ``jackal`` first, then each dynamic obstacle *present* now; an absent one is
left out, as a deleted Gazebo model is), ``/collision_dynamic`` (std_msgs/Bool: the latest
contact since the teleport was with a moving obstacle; ours) and, while someone listens,
``~dynamic_markers`` (visualization_msgs/MarkerArray: the present obstacles in purple with a
velocity arrow). The static obstacles are not in model_states (a BARN world has hundreds: they
are on the latched ``~world_markers``). The ROS backend turns model_states back into
:class:`~ros_jackal_ext.sim.geometry.ObstacleState` values with :func:`obstacle_states`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from geometry_msgs.msg import Point
from visualization_msgs.msg import Marker, MarkerArray

from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.ros import msgs
from ros_jackal_ext.sim.geometry import DynamicObstacle, ObstacleState, Pose2D

__all__ = ["ROBOT_MODEL", "dynamic_markers", "model_states_message", "obstacle_states"]

ROBOT_MODEL = "jackal"


def model_states_message(robot: Pose2D, velocity: tuple[float, float],
                         obstacles: Sequence[ObstacleState],
                         heights: Mapping[str, float] | None = None) -> Any:
    """The robot and the present obstacles as ``ModelStates`` (twists in the world frame)."""
    msg = msgs.ModelStates()
    v, w = velocity
    twist = conv.twist_msg(v * math.cos(robot.yaw), w)
    twist.linear.y = v * math.sin(robot.yaw)
    msg.name, msg.pose, msg.twist = [ROBOT_MODEL], [conv.pose_msg(robot)], [twist]
    for ob in obstacles:
        if not ob.present:
            continue
        pose = conv.pose_msg(Pose2D(ob.x, ob.y, ob.yaw))
        pose.position.z = 0.5 * (heights or {}).get(ob.name, 1.0)
        t = conv.twist_msg(ob.vx, 0.0)
        t.linear.y = ob.vy
        msg.name.append(ob.name)
        msg.pose.append(pose)
        msg.twist.append(t)
    return msg


def obstacle_states(msg: Any, shapes: Mapping[str, DynamicObstacle]) -> list[ObstacleState]:
    """``ModelStates`` -> the known obstacles' states; one not listed is absent (at its start)."""
    listed = {name: k for k, name in enumerate(msg.name)}
    out = []
    for name, ob in shapes.items():
        k = listed.get(name)
        if k is None:
            start = ob.start_pose()
            out.append(ObstacleState(name, start.x, start.y, start.yaw, 0.0, 0.0, False,
                                     ob.shape, ob.radius, ob.size_x, ob.size_y))
            continue
        pose = conv.pose2d_from_msg(msg.pose[k])
        twist = msg.twist[k]
        out.append(ObstacleState(name, pose.x, pose.y, pose.yaw, float(twist.linear.x),
                                 float(twist.linear.y), True, ob.shape, ob.radius, ob.size_x,
                                 ob.size_y))
    return out


def dynamic_markers(obstacles: Sequence[ObstacleState], heights: Mapping[str, float],
                    t: float) -> MarkerArray:
    """The present obstacles (purple) and their velocity over 1 s (arrows); the first clears."""
    out = MarkerArray()
    clear = Marker()
    clear.action = Marker.DELETEALL
    out.markers.append(clear)
    for index, ob in enumerate(obstacles):
        if not ob.present:
            continue
        height = heights.get(ob.name, 1.0)
        body = Marker()
        body.header.stamp = conv.stamp(t)
        body.header.frame_id = conv.WORLD_FRAME
        body.ns, body.id, body.action = "dynamic_obstacles", 2 * index, Marker.ADD
        body.pose = conv.pose_msg(Pose2D(ob.x, ob.y, ob.yaw))
        body.pose.position.z = 0.5 * height
        if ob.shape == "box":
            body.type = Marker.CUBE
            body.scale.x, body.scale.y = ob.size_x, ob.size_y
        else:
            body.type = Marker.CYLINDER
            body.scale.x = body.scale.y = 2.0 * ob.radius
        body.scale.z = height
        body.color.r, body.color.g, body.color.b, body.color.a = 0.59, 0.24, 0.78, 0.9
        arrow = Marker()
        arrow.header = body.header
        arrow.ns, arrow.id, arrow.action, arrow.type = ("dynamic_velocity", 2 * index + 1,
                                                        Marker.ADD, Marker.ARROW)
        z = height + 0.05
        arrow.points = [Point(ob.x, ob.y, z), Point(ob.x + ob.vx, ob.y + ob.vy, z)]
        arrow.pose.orientation.w = 1.0
        arrow.scale.x, arrow.scale.y, arrow.scale.z = 0.05, 0.12, 0.12
        arrow.color.r, arrow.color.g, arrow.color.b, arrow.color.a = 0.3, 0.0, 0.45, 1.0
        out.markers += [body, arrow]
    return out
