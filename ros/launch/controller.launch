<!-- The deployment node on a robot: remap the topics to the robot's.
     ROS_PACKAGE_PATH=$PWD/build/ros roslaunch hrlnav controller.launch agent:=dwa scan:=/front/scan
     Behind the full deployment stack (route guide, rotation shim, safety shield, back-up;
     needs a map server and localisation, e.g. amcl): ... deploy:=full
     A profile of your own, or one change: ... deploy:=my_robot.yaml deploy_set:="shield.margin_m=0.2"
     (docs/DEPLOYMENT.md) -->
<launch>
  <arg name="agent" default="dwa"/>
  <arg name="scan" default="scan"/>
  <arg name="odom" default="odom"/>
  <arg name="goal" default="move_base_simple/goal"/>
  <arg name="cmd_vel" default="cmd_vel"/>
  <arg name="map" default="map"/>
  <!-- deploy: none (the agent alone), full, or a deployment profile YAML -->
  <arg name="deploy" default="none"/>
  <!-- deploy_set: space-separated LAYER.KEY=VALUE or LAYER=on|off changes to the profile -->
  <arg name="deploy_set" default=""/>
  <node pkg="hrlnav" type="hrlnav_controller" name="hrlnav_controller" output="screen">
    <param name="agent" value="$(arg agent)"/>
    <param name="rate" value="5.0"/>
    <param name="timeout" value="0.5"/>
    <param name="goal_tolerance" value="0.5"/>
    <param name="odom_frame" value="odom"/>
    <param name="map_frame" value="map"/>
    <param name="deploy" value="$(arg deploy)"/>
    <param name="deploy_set" value="$(arg deploy_set)"/>
    <remap from="scan" to="$(arg scan)"/>
    <remap from="odom" to="$(arg odom)"/>
    <remap from="move_base_simple/goal" to="$(arg goal)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
    <remap from="map" to="$(arg map)"/>
  </node>
</launch>
