"""ROS 1 adapters: the sim node with Gazebo's interface, the env's ROS backend, the policy node.

Only this subpackage imports rospy. ``conversions`` turns simulator values into ROS messages and
back, ``msgs`` finds Gazebo's model-state types (the system's gazebo_msgs, else the one
setup.sh builds from catkin_msgs/), ``sim_node`` and ``nav_node`` (``policy_node`` is its alias)
hold the nodes' ``main()``, and ``ros_backend`` is the
env's :class:`~ros_jackal_ext.envs.backends.Backend` over ROS.

Everything here needs rospy, and every way in (``backend="ros"``, ``--backend ros``, the nodes)
imports this package first; where rospy is missing (a pip install without ROS) the import fails
with :data:`ROS_REQUIRED`, which the CLI prints as its one error line, instead of a
ModuleNotFoundError deep in a module.
"""

import sys
from importlib import util

from ros_jackal_ext.errors import RosJackalExtError

__all__ = ["ROS_REQUIRED", "conversions", "msgs", "nav_node", "policy_node", "ros_backend",
           "sim_node"]

ROS_REQUIRED = ("expected ROS 1 (rospy) for --backend ros, backend='ros' and the ROS nodes, got "
                f"none importable by {sys.executable}; set it up as the README says: ./setup.sh "
                "in a checkout on Debian 12, then .venv/bin/ros_jackal_ext (the rest of the "
                "package works without ROS)")

if util.find_spec("rospy") is None:
    raise RosJackalExtError(ROS_REQUIRED, where="ros_jackal_ext.ros")
