<?xml version="1.0"?>
<!-- The kinematic Jackal simulator with Gazebo's ROS interface, where jackal_gazebo's
     jackal_world.launch (+ jackal_helper's collision publisher) would be:
       roslaunch ros_jackal_ext sim.launch world:=world_3
       roslaunch ros_jackal_ext sim.launch world_name:=/path/to/some.world rviz:=true
       roslaunch ros_jackal_ext sim.launch real_time_factor:=10   (ten times faster than real time)
       roslaunch ros_jackal_ext sim.launch real_time_factor:=10 paced:=true
         (at most ten times, holding every lockstep_period for the controller's /cmd_vel)
       roslaunch ros_jackal_ext sim.launch realtime:=false    (lock-step, for the env)
       roslaunch ros_jackal_ext sim.launch world:=DIR/world_0.world plugins:=DIR/plugins  (DynaBARN) -->
<launch>
  <arg name="world" default="world_0" doc="a name in worlds/ (world_3, barn/world_0) or a .world path"/>
  <arg name="world_name" default="" doc="jackal_gazebo's name for the world path; overrides world"/>
  <arg name="gui" default="false" doc="open RViz (Gazebo's gui argument: our GUI is RViz)"/>
  <arg name="rviz" default="$(arg gui)" doc="open RViz with launch/jackal.rviz"/>
  <arg name="headless" default="true" doc="accepted for jackal_gazebo compatibility; no effect"/>
  <arg name="realtime" default="true" doc="1x wall speed; false = lock-step (one period per unpause)"/>
  <arg name="real_time_factor" default="1" doc="real-time mode: sim seconds per wall second, in (0, 1000]"/>
  <arg name="lockstep_period" default="0.2" doc="sim seconds per unpause in lock-step (the env's time_step); paced: the control period"/>
  <arg name="paced" default="false" doc="real-time mode: hold the clock at every lockstep_period until a /cmd_vel has arrived"/>
  <arg name="paced_wait" default="1.0" doc="paced: longest wall-clock hold at a boundary (s); then the clock goes on"/>
  <arg name="use_sim_time" default="true"/>
  <arg name="x" default="0"/>
  <arg name="y" default="0"/>
  <arg name="yaw" default="0"/>
  <arg name="domain_randomization" default=""
       doc="rehearsal imperfections: a preset (mild, realistic, harsh) and/or KEY=VALUE pairs as evaluate --perturb"/>
  <arg name="randomization_seed" default="0" doc="seed of the rehearsal imperfections"/>
  <arg name="plugins" default="" doc="folder of the model plugins the world names (DynaBARN's easylibobs_k.so): their models move"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="ros_jackal_ext" type="sim_node" name="sim_node" output="screen" required="true">
    <param name="world" value="$(eval arg('world_name') if arg('world_name') else arg('world'))"/>
    <param name="realtime" value="$(arg realtime)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="lockstep_period" value="$(arg lockstep_period)"/>
    <param name="paced" value="$(arg paced)"/>
    <param name="paced_wait" value="$(arg paced_wait)"/>
    <param name="spawn_x" value="$(arg x)"/>
    <param name="spawn_y" value="$(arg y)"/>
    <param name="spawn_yaw" value="$(arg yaw)"/>
    <param name="domain_randomization" type="str" value="$(arg domain_randomization)"/>
    <param name="randomization_seed" value="$(arg randomization_seed)"/>
    <param name="plugins" type="str" value="$(arg plugins)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find ros_jackal_ext)/launch/jackal.rviz"/>
</launch>
