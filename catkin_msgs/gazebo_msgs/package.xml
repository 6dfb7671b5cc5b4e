<?xml version="1.0"?>
<package format="3">
  <name>gazebo_msgs</name>
  <version>2.9.2</version>
  <description>
    The model-state subset of Gazebo's gazebo_msgs (ModelState, ModelStates, SetModelState,
    GetModelState), field for field and so with upstream's md5sums, for systems without
    gazebo_ros_pkgs (Debian packages none). Built by ros_jackal_ext's setup.sh only where no
    gazebo_msgs is installed; ros_jackal_ext's sim node serves these types.
  </description>
  <maintainer email="maintainers@ros-jackal-ext.org">ros_jackal_ext maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>

  <export>
    <architecture_independent/>
  </export>
</package>
