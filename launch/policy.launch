<?xml version="1.0"?>
<!-- The trained actor alone (nav.launch with no planner, as the node policy_node), against our sim
     node, Gazebo or a real Jackal:
       roslaunch ros_jackal_ext policy.launch   (model:=extended_fast, a shipped name)
       roslaunch ros_jackal_ext policy.launch model:=runs/x/policy.safetensors
     Send goals with RViz's "2D Nav Goal" (/move_base_simple/goal, frame odom) or the /move_base action. -->
<launch>
  <arg name="model" default="extended_fast"
       doc="a shipped model name (models/NAME.safetensors, see models/README.md; default: extended_fast, the
            shipped model of configs/td3_extended_fast.yaml) or an actor file written by save_policy, relative to the package root"/>
  <arg name="rate" default="0" doc="control rate (Hz); 0: the policy's own, 1 / the time_step its file records"/>
  <arg name="use_sim_time" default="true" doc="false on a real robot"/>
  <include file="$(find ros_jackal_ext)/launch/nav.launch">
    <arg name="node_name" value="policy_node"/>
    <!-- a name (no "/", no suffix) is paths.resolve_model's models/NAME.safetensors -->
    <arg name="policy" value="$(eval arg('model') if '/' in arg('model') or '.' in arg('model') else find('ros_jackal_ext') + '/models/' + arg('model') + '.safetensors')"/>
    <arg name="planner" value="none"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="use_sim_time" value="$(arg use_sim_time)"/>
  </include>
</launch>
