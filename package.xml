<?xml version="1.0"?>
<package format="3">
  <name>ros_jackal_ext</name>
  <version>0.1.0</version>
  <description>
    Mapless LiDAR navigation for the Clearpath Jackal with TD3: a fast kinematic simulator that speaks
    Gazebo's ROS interface, gymnasium envs, parallel actor/learner training over a shared buffer
    directory, and the thesis's 0-100 navigation score with rosbag analysis.
  </description>
  <maintainer email="maintainers@ros-jackal-ext.org">ros_jackal_ext maintainers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>gazebo_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <test_depend>rostest</test_depend>

  <export>
    <architecture_independent/>
  </export>
</package>
