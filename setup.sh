#!/usr/bin/env bash
# One-step set-up on a fresh Debian 12 machine, as root. Idempotent: a second run only checks.
#   1. Debian's ROS 1 (Noetic line) packages and the system tools the tests use;
#   2. .venv from /usr/bin/python3 --system-site-packages (so rospy is visible) with requirements.txt;
#   3. a catkin workspace in catkin_ws/ whose src/ links to this repository and to the message
#      packages of catkin_msgs/ the system lacks (gazebo_msgs, move_base_msgs), built with catkin_make;
#   4. the simulator's numba kernels compiled into numba's cache (sim/warmup.py), once, so that no
#      later process (an actor, a sim node, a test) compiles them against a deadline.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$repo"
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH   # Debian's python3 must win (catkin_pkg lives there)

apt_packages=(
  ros-core python3-rospy python3-sensor-msgs python3-geometry-msgs python3-nav-msgs python3-std-msgs
  python3-std-srvs ros-std-srvs python3-rosbag python3-roslaunch python3-rostest python3-tf2-ros
  rospack-tools catkin ros-message-generation python3-genpy ros-geometry-msgs ros-std-msgs
  ros-sensor-msgs ros-nav-msgs libstd-msgs-dev libgeometry-msgs-dev python3-venv python3-dev build-essential rviz xvfb imagemagick
  slurm-wlm munge debootstrap procps psmisc rosbash python3-visualization-msgs
  python3-actionlib python3-actionlib-msgs ros-actionlib-msgs libactionlib-msgs-dev
)
missing=()
for p in "${apt_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "[setup] apt: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "[setup] apt: all ${#apt_packages[@]} packages present"
fi

if [ ! -x .venv/bin/python ]; then
  echo "[setup] creating .venv"
  /usr/bin/python3 -m venv --system-site-packages .venv
fi
stamp=.venv/.requirements.sha
want="$(cat requirements.txt setup.py pyproject.toml package.xml | sha256sum | cut -d' ' -f1)"
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "[setup] pip: installing requirements"
  .venv/bin/python -m pip install -q --upgrade pip
  .venv/bin/python -m pip install -q -r requirements.txt
  .venv/bin/python -m pip install -q --no-build-isolation --no-deps -e .
  echo "$want" > "$stamp"
else
  echo "[setup] pip: requirements unchanged"
fi

echo "[setup] catkin_make in catkin_ws/"
# The package in catkin_ws/src is a real directory of links to the repository's top-level entries,
# not one link to the repository: that would contain catkin_ws itself, and rosrun (find -L) and
# roslaunch (os.walk followlinks) would then find every devel-space node several times (rosrun
# asks which to run) or walk the link loop.
pkg=catkin_ws/src/ros_jackal_ext
[ -L "$pkg" ] && rm "$pkg"
mkdir -p "$pkg"
for item in "$repo"/*; do
  case "$(basename "$item")" in catkin_ws | catkin_msgs) ;; *) ln -sfn "$item" "$pkg/" ;; esac
done
find "$pkg" -maxdepth 1 -xtype l -delete   # entries removed from the repository

without_workspace() {  # a colon-separated search path without the entries inside catkin_ws/
  local IFS=: kept=() entry
  for entry in $1; do [[ $entry == "$repo/catkin_ws"* ]] || kept+=("$entry"); done
  echo "${kept[*]}"
}
installed_elsewhere() {  # a ROS package outside this workspace: rospack finds it or Python imports it
  ROS_PACKAGE_PATH="$(without_workspace "${ROS_PACKAGE_PATH:-}")" rospack find "$1" >/dev/null 2>&1 ||
    PYTHONPATH="$(without_workspace "${PYTHONPATH:-}")" /usr/bin/python3 -c "import $1.msg" 2>/dev/null
}
# Our message packages only where the system has none (same md5sums either way): two packages of
# one name would make rospack warn and leave which one Python imports to the path order.
for msgs in "$repo"/catkin_msgs/*/; do
  name="$(basename "$msgs")"
  if installed_elsewhere "$name"; then
    echo "[setup] $name: using the installed package"
    rm -f "catkin_ws/src/$name"
    rm -rf "catkin_ws/devel/lib/python3/dist-packages/$name" "catkin_ws/devel/share/$name" \
      "catkin_ws/devel/include/$name"   # what an earlier build of ours left
  else
    ln -sfn "${msgs%/}" "catkin_ws/src/$name"
  fi
done
(cd catkin_ws && catkin_make -DPYTHON_EXECUTABLE="$repo/.venv/bin/python" -DCATKIN_ENABLE_TESTING=OFF \
   > build.log 2>&1) || { tail -40 catkin_ws/build.log; exit 1; }
echo "[setup] $(.venv/bin/python -m ros_jackal_ext.sim.warmup)"
echo "[setup] done. ROS users: source catkin_ws/devel/setup.bash"
