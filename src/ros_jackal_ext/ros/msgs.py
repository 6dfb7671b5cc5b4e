"""Gazebo's model-state message and services, from ``gazebo_msgs``: the system's, else ours.

Debian packages no gazebo_msgs, so ``setup.sh`` builds ``catkin_msgs/gazebo_msgs`` (the subset
the sim node serves, field for field upstream's, same md5sums) and ``catkin_msgs/move_base_msgs``
into ``catkin_ws/devel``, where a third-party client finds them after sourcing the workspace.
When it is not sourced (``.venv/bin/ros_jackal_ext``, nodes started without ``setup.bash``),
the devel space's Python directory is appended to ``sys.path``: last, so an installed
gazebo_msgs still wins, and ``move_base_msgs`` becomes importable the same way.
"""

from __future__ import annotations

import importlib
import sys
from pathlib import Path
from types import ModuleType

from ros_jackal_ext.errors import RosJackalExtError
from ros_jackal_ext.paths import package_root

__all__ = ["GetModelState", "GetModelStateRequest", "ModelState", "ModelStates", "SetModelState",
           "SetModelStateRequest", "devel_python_dir", "import_message_modules"]


def devel_python_dir() -> Path:
    """The Python directory of the catkin devel space next to the package."""
    return package_root() / "catkin_ws/devel/lib/python3/dist-packages"


def import_message_modules(*names: str) -> list[ModuleType]:
    """Import ``names`` (e.g. ``gazebo_msgs.srv``), falling back on the devel space.

    Raises:
        RosJackalExtError: a module is neither installed nor in the built workspace.
    """
    try:
        return [importlib.import_module(name) for name in names]
    except ImportError:
        devel = str(devel_python_dir())
        if devel not in sys.path:
            sys.path.append(devel)
    try:
        return [importlib.import_module(name) for name in names]
    except ImportError as err:
        msg = (f"expected {', '.join(names)} installed or generated in {devel}, got "
               f"{err}; run ./setup.sh (catkin_make) or source catkin_ws/devel/setup.bash")
        raise RosJackalExtError(msg, where="ros_jackal_ext.ros.msgs", field=err.name) \
            from err


_msg, _srv = import_message_modules("gazebo_msgs.msg", "gazebo_msgs.srv")

ModelState = _msg.ModelState
ModelStates = _msg.ModelStates
SetModelState = _srv.SetModelState
SetModelStateRequest = _srv.SetModelStateRequest
GetModelState = _srv.GetModelState
GetModelStateRequest = _srv.GetModelStateRequest
