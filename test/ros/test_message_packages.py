"""gazebo_msgs and move_base_msgs as clients import them: upstream's md5sums, from any shell.

The expected md5sums are upstream's: the gazebo_msgs ones as gazebo_ros_pkgs' generated code for
ROS Jade and later prints them (GetModelState changed in Jade), the move_base_msgs ones from
Debian's python3-move-base-msgs 1.14.1 (navigation_msgs' own generation). Whichever package is
installed (the system's, or ours from catkin_msgs/, which setup.sh builds where there is none),
these are what a client compares; ``test_our_definitions_hash_to_upstreams`` checks ours even
where the system's wins.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from ros_jackal_ext.paths import package_root
from ros_jackal_ext.ros import msgs

REPO = package_root()
DEVEL_SETUP = REPO / "catkin_ws/devel/setup.bash"
GAZEBO_MSGS = {
    "msg.ModelState": "9330fd35f2fcd82d457e54bd54e10593",
    "msg.ModelStates": "48c080191eb15c41858319b4d8a609c2",
    "srv.GetModelState": "4c515e936d3319c9610c559c60bfc3d4",
    "srv.GetModelStateRequest": "19d412713cefe4a67437e17a951e759e",
    "srv.GetModelStateResponse": "ccd51739bb00f0141629e87b792e92b9",
    "srv.SetModelState": "5b3ab0281d4f5445def017e3a2e4a07b",
    "srv.SetModelStateRequest": "cb042b0e91880f4661b29ea5b6234350",
    "srv.SetModelStateResponse": "2ec6f3eff0161f4257b808b12bc830c2",
}
MOVE_BASE_MSGS = {
    "msg.MoveBaseAction": "70b6aca7c7f7746d8d1609ad94c80bb8",
    "msg.MoveBaseActionGoal": "660d6895a1b9a16dce51fbdd9a64a56b",
    "msg.MoveBaseActionResult": "1eb06eeff08fa7ea874431638cb52332",
    "msg.MoveBaseActionFeedback": "7d1870ff6e0decea702b943b5af0b42e",
    "msg.MoveBaseGoal": "257d089627d7eb7136c24d3593d05a16",
    "msg.MoveBaseResult": "d41d8cd98f00b204e9800998ecf8427e",
    "msg.MoveBaseFeedback": "3fb824c456a757373a226f6d08071bf0",
    "msg.RecoveryStatus": "a2488e0805e1529a31044786ee1a2623",
}
UNSOURCED = {k: v for k, v in os.environ.items()
             if k not in ("PYTHONPATH", "ROS_PACKAGE_PATH", "CMAKE_PREFIX_PATH")}


def _md5sums(package: str, expected: dict[str, str]) -> dict[str, str]:
    modules = dict(zip(("msg", "srv"), msgs.import_message_modules(
        *sorted({f"{package}.{key.split('.')[0]}" for key in expected})), strict=False))
    return {key: getattr(modules[key.split(".")[0]], key.split(".")[1])._md5sum
            for key in expected}


@pytest.fixture(scope="module")
def workspace() -> Path:
    if not DEVEL_SETUP.is_file():
        pytest.skip("catkin workspace not built (run ./setup.sh)")
    return DEVEL_SETUP


@pytest.mark.usefixtures("workspace")
@pytest.mark.parametrize(("package", "expected"), [("gazebo_msgs", GAZEBO_MSGS),
                                                   ("move_base_msgs", MOVE_BASE_MSGS)])
def test_installed_types_have_upstreams_md5sums(package, expected):
    assert _md5sums(package, expected) == expected


def test_a_client_imports_them_after_sourcing_the_workspace(workspace):
    """What the BARN Challenge's run.py and gazebo_simulation.py import, in the system Python."""
    code = ("from gazebo_msgs.msg import ModelState\n"
            "from gazebo_msgs.srv import SetModelState, GetModelState\n"
            "from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal\n"
            "print(SetModelState._md5sum, GetModelState._md5sum, MoveBaseAction._md5sum,"
            " MoveBaseGoal()._md5sum)")
    out = subprocess.run(["bash", "-c", f"source {workspace} && exec /usr/bin/python3 -c '{code}'"],
                         env=UNSOURCED, capture_output=True, text=True, timeout=60, check=True)
    assert out.stdout.split() == [GAZEBO_MSGS["srv.SetModelState"],
                                  GAZEBO_MSGS["srv.GetModelState"],
                                  MOVE_BASE_MSGS["msg.MoveBaseAction"],
                                  MOVE_BASE_MSGS["msg.MoveBaseGoal"]]


@pytest.mark.usefixtures("workspace")
def test_the_package_finds_them_with_nothing_sourced():
    """``.venv/bin/ros_jackal_ext`` and nodes started without setup.bash: the devel fallback."""
    code = ("from ros_jackal_ext.ros import msgs\n"
            "(mb,) = msgs.import_message_modules('move_base_msgs.msg')\n"
            "print(msgs.GetModelState._type, mb.MoveBaseGoal._type)")
    out = subprocess.run([sys.executable, "-c", code], env=UNSOURCED, capture_output=True,
                         text=True, timeout=60, check=True)
    assert out.stdout.split() == ["gazebo_msgs/GetModelState", "move_base_msgs/MoveBaseGoal"]


def test_our_definitions_hash_to_upstreams(tmp_path):
    """catkin_msgs/ through genmsg (and actionlib_msgs' genaction), whichever package is in use."""
    genmsg = pytest.importorskip("genmsg")
    from genmsg import msg_loader

    genaction = Path("/usr/lib/actionlib_msgs/genaction.py")
    if not genaction.is_file():
        pytest.skip("actionlib_msgs' genaction.py is not installed (run ./setup.sh)")
    ours = REPO / "catkin_msgs"
    subprocess.run([sys.executable, str(genaction), str(ours / "move_base_msgs/action/"
                    "MoveBase.action"), "-o", str(tmp_path)], capture_output=True, check=True)
    search = {pkg: [f"/usr/share/{pkg}/msg"] for pkg in ("std_msgs", "geometry_msgs",
                                                          "actionlib_msgs")}
    search["gazebo_msgs"] = [str(ours / "gazebo_msgs/msg")]
    search["move_base_msgs"] = [str(tmp_path), str(ours / "move_base_msgs/msg")]
    context = msg_loader.MsgContext.create_default()
    got = {}
    for package, expected in (("gazebo_msgs", GAZEBO_MSGS), ("move_base_msgs", MOVE_BASE_MSGS)):
        for key in expected:
            kind, name = key.split(".")
            if name.endswith(("Request", "Response")):
                continue  # a service's halves are hashed into the service's md5sum
            path = ours / package / kind / f"{name}.{kind}"
            path = path if path.is_file() else tmp_path / f"{name}.{kind}"  # from the action
            load = msg_loader.load_msg_from_file if kind == "msg" else \
                msg_loader.load_srv_from_file
            spec = load(context, str(path), f"{package}/{name}")
            msg_loader.load_depends(context, spec, search)
            got[key] = genmsg.compute_md5(context, spec)
    assert got == {k: v for k, v in {**GAZEBO_MSGS, **MOVE_BASE_MSGS}.items()
                   if not k.endswith(("Request", "Response"))}
