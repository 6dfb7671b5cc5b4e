#!/usr/bin/env bash
# Regenerates docs/images/rviz.png: bringup.launch (sim node + nav node + RViz) under Xvfb, one
# goal sent through the /move_base action (what a move_base client does; RViz's 2D Nav Goal
# publishes /move_base_simple/goal, which the same node takes), a screenshot while it drives.
#   docs/images/rviz_screenshot.sh [MODEL]   (default: extended_fast, the shipped fast model)
# The goal is in odom, which starts where the robot starts (docs/deploy.md, "Frames"): from the
# spawn (1, 5) facing -y, odom (0, -11) is the world point (1, -6).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$repo"
export PATH=/usr/bin:$PATH
set +u; source catkin_ws/devel/setup.bash; set -u
work="$(mktemp -d)"
model="${1:-extended_fast}"
port=$(.venv/bin/python -c "import socket; s=socket.socket(); s.bind(('localhost',0)); print(s.getsockname()[1])")
export ROS_MASTER_URI=http://localhost:$port ROS_HOME=$work
Xvfb :77 -screen 0 1280x800x24 >/dev/null 2>&1 & xvfb=$!
trap 'kill -INT $launch 2>/dev/null; wait $launch 2>/dev/null; kill $xvfb; rm -rf "$work"' EXIT
DISPLAY=:77 LIBGL_ALWAYS_SOFTWARE=1 roslaunch -p "$port" ros_jackal_ext bringup.launch \
  world:=world_3 model:="$model" x:=1.0 y:=5.0 yaw:=-1.5708 >"$work/launch.log" 2>&1 & launch=$!
for _ in $(seq 120); do   # at most 60 s for the sim node
  rosservice list 2>/dev/null | grep -q /gazebo/get_model_state && break; sleep 0.5
done
sleep 8   # RViz starts (software GL)
timeout 60 .venv/bin/python - <<'PY'
import actionlib, rospy
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
rospy.init_node("screenshot_client", anonymous=True)
client = actionlib.SimpleActionClient("/move_base", MoveBaseAction)
assert client.wait_for_server(rospy.Duration(30)), "no /move_base server"
goal = MoveBaseGoal()
goal.target_pose.header.frame_id = "odom"
goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = 0.0, -11.0
goal.target_pose.pose.orientation.w = 1.0
client.send_goal(goal)
PY
sleep 9   # the policy drives part of the way
DISPLAY=:77 import -window root docs/images/rviz.png
timeout 10 rostopic echo -n1 /policy_node/status
