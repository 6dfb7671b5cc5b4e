<?xml version="1.0"?>
<package format="3">
  <name>move_base_msgs</name>
  <version>1.14.1</version>
  <description>
    move_base's action (MoveBase: target_pose, no result, base_position feedback) and
    RecoveryStatus, as navigation_msgs defines them (same md5sums), generated through
    actionlib_msgs. Built by ros_jackal_ext's setup.sh only where no move_base_msgs is
    installed, so that move_base clients (the BARN Challenge's run.py) import it.
  </description>
  <maintainer email="maintainers@ros-jackal-ext.org">ros_jackal_ext maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>actionlib_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>

  <export>
    <architecture_independent/>
  </export>
</package>
