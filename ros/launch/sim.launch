<!-- The simulator, the controller and RViz: watch the robot drive a scenario.
     ROS_PACKAGE_PATH=$PWD/build/ros roslaunch hrlnav sim.launch scenario:=mall agent:=dwa -->
<launch>
  <arg name="scenario" default="mall"/>
  <arg name="agent" default="dwa"/>
  <arg name="seed" default="0"/>
  <arg name="rviz" default="true"/>
  <!-- deploy: none, full or a deployment profile YAML (docs/DEPLOYMENT.md) -->
  <arg name="deploy" default="none"/>
  <node pkg="hrlnav" type="hrlnav_sim" name="hrlnav_sim" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <include file="$(find hrlnav)/launch/controller.launch">
    <arg name="agent" value="$(arg agent)"/>
    <arg name="deploy" value="$(arg deploy)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find hrlnav)/rviz/hrlnav.rviz"/>
</launch>
