"""ROS names shared with Gazebo, jackal_helper and move_base: topics, services and frames.

One home for every name that the sim node, the policy node, the launcher, the bag recorder and the
bag reader use, so a node and the bag of its run cannot disagree. Plain strings, no rospy: the
bags (``bags/``) write and read ROS 1 files without ROS. Names and frames follow Gazebo +
jackal_gazebo and REP 105 (``odom`` -> ``base_link`` -> ``front_laser``).
"""

from __future__ import annotations

__all__ = [
    "BASE_FRAME",
    "CLOCK",
    "CMD_VEL",
    "CMD_VEL_CONTROLLER",
    "COLLISION",
    "COLLISION_COUNT",
    "COLLISION_DYNAMIC",
    "GET_MODEL_STATE",
    "GOAL",
    "MODEL_STATES",
    "ODOM",
    "ODOM_FRAME",
    "PAUSE_PHYSICS",
    "PLAN",
    "RESET_WORLD",
    "SCAN",
    "SET_MODEL_STATE",
    "TF",
    "TF_STATIC",
    "UNPAUSE_PHYSICS",
]

# -- topics ------------------------------------------------------------------------------------
SCAN = "/front/scan"
"""sensor_msgs/LaserScan of the front LMS1xx (jackal_description's ``front_laser``)."""
ODOM = "/odometry/filtered"
"""nav_msgs/Odometry, odom -> base_link (robot_localization's output on the Jackal)."""
TF = "/tf"
TF_STATIC = "/tf_static"
CMD_VEL = "/cmd_vel"
"""geometry_msgs/Twist the policy (or move_base) sends."""
CMD_VEL_CONTROLLER = "/jackal_velocity_controller/cmd_vel"
"""jackal_control's own command topic; the sim node listens to both, as Gazebo's twist mux does."""
COLLISION = "/collision"
"""std_msgs/Bool of jackal_helper's collision publisher (Gazebo publishes only ``true``)."""
COLLISION_COUNT = "/collision_count"
"""std_msgs/UInt32, contact events since the last teleport (ours, not Gazebo's)."""
COLLISION_DYNAMIC = "/collision_dynamic"
"""std_msgs/Bool, the latest contact since the teleport was with a moving obstacle (ours)."""
MODEL_STATES = "/gazebo/model_states"
"""gazebo_msgs/ModelStates: the robot and the moving obstacles (gazebo_ros's topic)."""
CLOCK = "/clock"
GOAL = "/move_base_simple/goal"
"""geometry_msgs/PoseStamped, RViz's "2D Nav Goal"."""
PLAN = "/move_base/NavfnROS/plan"
RUN_META = "/ros_jackal_ext/run_meta"
"""Ours, in recorded bags: std_msgs/String, JSON of how the run was made (its score preset)."""
"""nav_msgs/Path of the global planner (move_base's NavfnROS name)."""

# -- services (gazebo_ros) ---------------------------------------------------------------------
PAUSE_PHYSICS = "/gazebo/pause_physics"
UNPAUSE_PHYSICS = "/gazebo/unpause_physics"
RESET_WORLD = "/gazebo/reset_world"
SET_MODEL_STATE = "/gazebo/set_model_state"
GET_MODEL_STATE = "/gazebo/get_model_state"

# -- frames (REP 105) --------------------------------------------------------------------------
ODOM_FRAME = "odom"
BASE_FRAME = "base_link"
