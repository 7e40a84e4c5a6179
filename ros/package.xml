<?xml version="1.0"?>
<package format="2">
  <name>hrlnav</name>
  <version>0.1.0</version>
  <description>Adaptive and explainable navigation skills via hierarchical deep RL: simulator and deployment nodes.</description>
  <maintainer email="hrlnav@example.org">hrlnav developers</maintainer>
  <license>MIT</license>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>rosbag</depend>
</package>
