<?xml version="1.0"?>
<!-- The navigation stack that barn and evaluate measure, as move_base: the /move_base action
     (move_base_msgs/MoveBaseAction), /move_base_simple/goal (RViz's 2D Nav Goal), /cmd_vel at the
     driver's period and the planner's path on /move_base/NavfnROS/plan; goals in odom, or any frame
     TF brings into odom. Against our sim node, Gazebo or a real Jackal:
       roslaunch ros_jackal_ext nav.launch model:=barn+dwa planner:=recovery   (the BARN result)
       roslaunch ros_jackal_ext nav.launch model:=extended_fast planner:=global lookahead:=2.0 -->
<launch>
  <arg name="model" default="extended_fast"
       doc="the driver, as the CLI's model option names it: a shipped model name (models/NAME.safetensors), an
            actor file (relative to the package root), NAME+dwa (the policy behind the DWA shield) or dwa"/>
  <arg name="planner" default="none"
       doc="none: the driver sees the goal | global: the mapless planner's local goal | recovery: DWA on
            that goal takes over a stuck robot"/>
  <arg name="lookahead" default="1.0" doc="the planner's local goal distance along its plan (m); with a planner"/>
  <arg name="rate" default="0" doc="control rate (Hz); 0: the driver's own, 1 / the time_step its file records"/>
  <arg name="use_sim_time" default="true" doc="false on a real robot"/>
  <arg name="node_name" default="nav_node" doc="the node's name (policy.launch: policy_node)"/>
  <arg name="policy" default="$(arg model)" doc="the node's ~policy (policy.launch passes the resolved file)"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="ros_jackal_ext" type="nav_node" name="$(arg node_name)" output="screen">
    <param name="policy" value="$(arg policy)"/>
    <param name="planner" value="$(arg planner)"/>
    <param name="lookahead" value="$(arg lookahead)"/>
    <param name="rate" value="$(arg rate)"/>
  </node>
</launch>
