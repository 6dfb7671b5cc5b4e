"""Gazebo's model-state message and services: ``gazebo_msgs`` when installed, else ours.

Debian packages no gazebo_msgs, so this package generates ``ros_jackal_ext/ModelState``,
``ModelStates`` (the ``/gazebo/model_states`` topic), ``SetModelState`` and ``GetModelState``
from field-for-field copies (same md5sums, so a client built against either talks to a server
built against the other). The generated Python lives in
the catkin devel space; when the workspace is not sourced (``.venv/bin/ros_jackal_ext``), the
devel space of ``catkin_ws/`` next to the package is added to this package's search path.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from ros_jackal_ext.errors import RosJackalExtError

__all__ = ["GetModelState", "GetModelStateRequest", "ModelState", "ModelStates", "SetModelState",
           "SetModelStateRequest", "source"]


def _devel_package_dir() -> str:
    from ros_jackal_ext.paths import package_root

    return str(package_root() / "catkin_ws/devel/lib/python3/dist-packages/ros_jackal_ext")


def _load() -> tuple[ModuleType, ModuleType, str]:
    try:
        return (importlib.import_module("gazebo_msgs.msg"),
                importlib.import_module("gazebo_msgs.srv"), "gazebo_msgs")
    except ImportError:
        pass
    import ros_jackal_ext

    try:
        return (importlib.import_module("ros_jackal_ext.msg"),
                importlib.import_module("ros_jackal_ext.srv"), "ros_jackal_ext")
    except ImportError:
        devel = _devel_package_dir()
        if devel not in ros_jackal_ext.__path__:
            ros_jackal_ext.__path__.append(devel)
    try:
        return (importlib.import_module("ros_jackal_ext.msg"),
                importlib.import_module("ros_jackal_ext.srv"), "ros_jackal_ext")
    except ImportError as err:
        msg = (f"expected gazebo_msgs or the generated ros_jackal_ext.msg/srv (in {devel}), "
               "got neither; run ./setup.sh (catkin_make) or source catkin_ws/devel/setup.bash")
        raise RosJackalExtError(msg, where="ros_jackal_ext.ros.msgs", field="ModelState") from err


_msg, _srv, source = _load()
"""Which package the types came from: ``"gazebo_msgs"`` or ``"ros_jackal_ext"``."""

ModelState = _msg.ModelState
ModelStates = _msg.ModelStates
SetModelState = _srv.SetModelState
SetModelStateRequest = _srv.SetModelStateRequest
GetModelState = _srv.GetModelState
GetModelStateRequest = _srv.GetModelStateRequest
