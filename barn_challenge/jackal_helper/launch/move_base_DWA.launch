<?xml version="1.0"?>
<!-- The BARN Challenge's move_base_DWA.launch (run.py's navigation block), answered by
     ros_jackal_ext's navigation node: the /move_base MoveBaseAction server, goals in odom, /cmd_vel.
     The stack is the one `ros_jackal_ext barn` measures: the shipped barn policy behind the DWA
     shield, the mapless planner as its recovery. -->
<launch>
  <arg name="model" default="barn+dwa"/>
  <arg name="planner" default="recovery"/>
  <arg name="lookahead" default="1.0"/>
  <include file="$(find ros_jackal_ext)/launch/nav.launch">
    <arg name="model" value="$(arg model)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="lookahead" value="$(arg lookahead)"/>
  </include>
</launch>
