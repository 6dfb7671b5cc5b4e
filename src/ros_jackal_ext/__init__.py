"""Mapless LiDAR navigation for the Jackal with TD3, on a fast Gazebo-compatible simulator."""

import importlib.util as _util
import os as _os

# A catkin devel space reaches the sources through catkin_ws/src's links: load the modules from
# their real files, so that numba's cache (keyed by each source file's path) is the one that
# setup.sh filled, not a second one compiled cold by the first sim node.
__path__[:] = list(dict.fromkeys(_os.path.realpath(entry) for entry in __path__))

# ROS's command-line tools (rosservice, rosmsg, rostopic) run under Debian's python3, which has no
# gymnasium, and import this package to reach the generated ros_jackal_ext.msg/srv types.
if _util.find_spec("gymnasium") is not None:
    from ros_jackal_ext.envs.registration import register_envs as _register_envs

    _register_envs()
