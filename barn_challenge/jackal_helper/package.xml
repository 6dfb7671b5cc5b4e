<?xml version="1.0"?>
<package format="2">
  <name>jackal_helper</name>
  <version>0.1.0</version>
  <description>
    A stand-in for the BARN Challenge's jackal_helper (Daffan/the-barn-challenge) that points the
    challenge's run.py at ros_jackal_ext: gazebo_launch.launch starts our kinematic sim node
    (sim.launch) instead of Gazebo, move_base_DWA.launch starts our navigation node (nav.launch,
    barn+dwa with the recovery) instead of move_base. Launch files only; it holds no worlds: link
    your BARN worlds to worlds/BARN (docs/barn_challenge.md).
  </description>
  <maintainer email="ros_jackal_ext@example.com">ros_jackal_ext</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>ros_jackal_ext</exec_depend>
  <exec_depend>roslaunch</exec_depend>
</package>
