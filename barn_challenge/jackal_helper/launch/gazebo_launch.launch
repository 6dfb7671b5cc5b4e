<?xml version="1.0"?>
<!-- The BARN Challenge's gazebo_launch.launch, answered by ros_jackal_ext's kinematic sim node
     (Gazebo's ROS interface: /gazebo/set_model_state, /gazebo/get_model_state, /collision, ...).
     run.py launches it as:  roslaunch .../gazebo_launch.launch world_name:=W gui:=false
     The challenge spawns at the origin and teleports to (-2.25, 3, 1.57); we spawn there, so the
     teleport moves nothing and odom (which starts at the spawn) puts the goal (0, 10) at the world
     point (-2.25, 13) either way. real_time_factor 10 and paced: sim time runs at most ten times
     the wall clock and holds every 0.2 s for nav_node's /cmd_vel (up to 1 s of wall time), so
     run.py, which polls on sim time, never sees a controller outrun by the clock. -->
<launch>
  <arg name="use_sim_time" default="true"/>
  <arg name="gui" default="false" doc="true opens RViz (our GUI)"/>
  <arg name="headless" default="true" doc="accepted, no effect"/>
  <arg name="world_name" default="$(find jackal_helper)/worlds/BARN/world_0.world"/>
  <arg name="front_laser" default="false" doc="accepted, no effect: our Jackal has its front laser"/>
  <arg name="config" default="base" doc="accepted, no effect"/>
  <arg name="joystick" default="false" doc="accepted, no effect"/>
  <arg name="x" default="-2.25"/>
  <arg name="y" default="3"/>
  <arg name="yaw" default="1.57"/>
  <arg name="real_time_factor" default="10"/>
  <arg name="paced" default="true" doc="false: the plain real-time sim (docs/barn_challenge.md's unpaced rows)"/>

  <include file="$(find ros_jackal_ext)/launch/sim.launch">
    <arg name="world_name" value="$(arg world_name)"/>
    <arg name="gui" value="$(arg gui)"/>
    <arg name="headless" value="$(arg headless)"/>
    <arg name="use_sim_time" value="$(arg use_sim_time)"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="yaw" value="$(arg yaw)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="paced" value="$(arg paced)"/>
  </include>
</launch>
