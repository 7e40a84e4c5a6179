<!-- The deployment node on a robot: remap the topics to the robot's.
     ROS_PACKAGE_PATH=$PWD/build/ros roslaunch hrlnav controller.launch agent:=dwa scan:=/front/scan
     With a map server and localisation (amcl): ... route_guide:=true
     The deployment stack of docs/RESULTS.md: ... route_guide:=true rotation_shim:=true shield:=true shield_margin:=0.1 back_up:=true -->
<launch>
  <arg name="agent" default="dwa"/>
  <arg name="scan" default="scan"/>
  <arg name="odom" default="odom"/>
  <arg name="goal" default="move_base_simple/goal"/>
  <arg name="cmd_vel" default="cmd_vel"/>
  <!-- route_guide: follow a route planned on the map topic (needs map -> odom in tf) -->
  <arg name="route_guide" default="false"/>
  <arg name="lookahead" default="3.0"/>
  <arg name="map" default="map"/>
  <!-- shield: a safety shield between the agent and cmd_vel (keeps shield_margin m round the footprint) -->
  <arg name="shield" default="false"/>
  <arg name="shield_margin" default="0.2"/>
  <!-- shield_noise_factor: > 0, the margin grows to this many times the scan noise read off the scans -->
  <arg name="shield_noise_factor" default="0.0"/>
  <!-- rotation_shim: turn in place towards a goal or waypoint more than shim_angle rad to the side -->
  <arg name="rotation_shim" default="false"/>
  <arg name="shim_angle" default="1.0"/>
  <!-- back_up: after back_up_after s standing still, back up back_up_distance m (cmd_vel then carries negative speeds) -->
  <arg name="back_up" default="false"/>
  <arg name="back_up_after" default="2.0"/>
  <!-- back_up_people_wait: where something moved in front while it stood, back up only after this many s (0: off) -->
  <arg name="back_up_people_wait" default="0.0"/>
  <arg name="back_up_distance" default="0.5"/>
  <arg name="back_up_speed" default="0.2"/>
  <node pkg="hrlnav" type="hrlnav_controller" name="hrlnav_controller" output="screen">
    <param name="agent" value="$(arg agent)"/>
    <param name="rate" value="5.0"/>
    <param name="timeout" value="0.5"/>
    <param name="goal_tolerance" value="0.5"/>
    <param name="odom_frame" value="odom"/>
    <param name="route_guide" value="$(arg route_guide)"/>
    <param name="lookahead" value="$(arg lookahead)"/>
    <param name="map_frame" value="map"/>
    <param name="shield" value="$(arg shield)"/>
    <param name="shield_margin" value="$(arg shield_margin)"/>
    <param name="shield_noise_factor" value="$(arg shield_noise_factor)"/>
    <param name="rotation_shim" value="$(arg rotation_shim)"/>
    <param name="shim_angle" value="$(arg shim_angle)"/>
    <param name="back_up" value="$(arg back_up)"/>
    <param name="back_up_after" value="$(arg back_up_after)"/>
    <param name="back_up_people_wait" value="$(arg back_up_people_wait)"/>
    <param name="back_up_distance" value="$(arg back_up_distance)"/>
    <param name="back_up_speed" value="$(arg back_up_speed)"/>
    <remap from="scan" to="$(arg scan)"/>
    <remap from="odom" to="$(arg odom)"/>
    <remap from="move_base_simple/goal" to="$(arg goal)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
    <remap from="map" to="$(arg map)"/>
  </node>
</launch>
