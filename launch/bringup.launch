<?xml version="1.0"?>
<!-- Sim node (real time) + policy node + RViz: click "2D Nav Goal" and watch the policy drive.
       roslaunch ros_jackal_ext bringup.launch   (world_0, the shipped model extended_fast)
       roslaunch ros_jackal_ext bringup.launch world:=world_3 model:=runs/x/policy.safetensors -->
<launch>
  <arg name="world" default="world_0" doc="a name in worlds/ or a .world path"/>
  <arg name="model" default="extended_fast"
       doc="a shipped model name (models/NAME.safetensors, see models/README.md; default: extended_fast, the
            shipped model of configs/td3_extended_fast.yaml) or an actor file written by save_policy, relative to the package root"/>
  <arg name="rviz" default="true"/>
  <arg name="x" default="0"/>
  <arg name="y" default="0"/>
  <arg name="yaw" default="0"/>
  <arg name="domain_randomization" default=""
       doc="rehearse against a noisy robot: a preset (e.g. realistic) and/or KEY=VALUE pairs"/>
  <arg name="plugins" default="" doc="DynaBARN: the folder of the plugins that move the world's cylinders"/>
  <include file="$(find ros_jackal_ext)/launch/sim.launch">
    <arg name="plugins" value="$(arg plugins)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="rviz" value="false"/>
    <arg name="realtime" value="true"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="yaw" value="$(arg yaw)"/>
    <arg name="domain_randomization" value="$(arg domain_randomization)"/>
  </include>
  <include file="$(find ros_jackal_ext)/launch/policy.launch">
    <arg name="model" value="$(arg model)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find ros_jackal_ext)/launch/jackal.rviz"/>
</launch>
