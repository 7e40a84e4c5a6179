// hrlnav_controller: the deployment node. Subscribes scan (sensor_msgs/LaserScan),
// odom (nav_msgs/Odometry) and move_base_simple/goal (geometry_msgs/PoseStamped,
// transformed into the odometry frame); publishes cmd_vel (geometry_msgs/Twist) at
// a fixed rate and the agent's explanation on ~skill. ~deploy names the deployment
// profile (none, full or a profile YAML; ~deploy_set: space-separated LAYER.KEY=VALUE
// changes), as `hrlnav eval --deploy`/`--set`. With a route layer it also subscribes
// map (nav_msgs/OccupancyGrid), keeps the goal in the map frame, follows a route
// planned on the map (map -> odom from tf) and publishes it on ~route (nav_msgs/Path)
// and its waypoint on ~waypoint (geometry_msgs/PointStamped).
// All decisions live in hrlnav::ros_bridge::ControllerCore; this file converts messages.
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Float32MultiArray.h>
#include <std_msgs/String.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/Marker.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <sstream>

#include "hrlnav/ros_bridge/controller_core.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

double stamp_or_now(const ros::Time& t) { return t.isZero() ? ros::Time::now().toSec() : t.toSec(); }

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "hrlnav_controller", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");

  hrlnav::ros_bridge::ControllerSettings settings;
  double rate_hz = 5.0;
  std::string odom_frame = "odom";
  pnh.param<std::string>("agent", settings.agent, "dwa");
  pnh.param("timeout", settings.timeout_s, 0.5);
  pnh.param("goal_tolerance", settings.goal_tolerance, 0.5);
  pnh.param("rate", rate_hz, 5.0);
  pnh.param<std::string>("odom_frame", odom_frame, "odom");
  std::string map_frame = "map";
  pnh.param<std::string>("deploy", settings.deploy, "none");
  std::string deploy_set;
  pnh.param<std::string>("deploy_set", deploy_set, "");
  std::istringstream words(deploy_set);
  for (std::string w; words >> w;) settings.deploy_settings.push_back(w);
  pnh.param("occupied_threshold", settings.occupied_threshold, 65);
  pnh.param<std::string>("map_frame", map_frame, "map");
  if (!(rate_hz > 0.0)) {
    ROS_FATAL("~rate must be positive, got %f", rate_hz);
    return 1;
  }
  std::unique_ptr<hrlnav::ros_bridge::ControllerCore> core;
  try {
    core = std::make_unique<hrlnav::ros_bridge::ControllerCore>(settings);
  } catch (const std::exception& e) {
    ROS_FATAL("hrlnav_controller: %s", e.what());
    return 1;
  }

  ros::Publisher cmd_pub = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  ros::Publisher skill_pub = pnh.advertise<std_msgs::Float32MultiArray>("skill", 1);
  ros::Publisher marker_pub = pnh.advertise<visualization_msgs::Marker>("skill_marker", 1);
  ros::Publisher status_pub = pnh.advertise<std_msgs::String>("status", 1, true);
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener(tf_buffer);
  std::string frame_of_odom = odom_frame;

  ros::Subscriber scan_sub =
      nh.subscribe<sensor_msgs::LaserScan>("scan", 1, [&](const sensor_msgs::LaserScanConstPtr& m) {
        hrlnav::ros_bridge::LaserScanData s;
        s.stamp = stamp_or_now(m->header.stamp);
        s.angle_min = m->angle_min;
        s.angle_increment = m->angle_increment;
        s.range_min = m->range_min;
        s.range_max = m->range_max;
        s.ranges = m->ranges;
        core->on_scan(s);
      });
  ros::Subscriber odom_sub = nh.subscribe<nav_msgs::Odometry>("odom", 1, [&](const nav_msgs::OdometryConstPtr& m) {
    if (!m->header.frame_id.empty()) frame_of_odom = m->header.frame_id;
    core->on_odom({stamp_or_now(m->header.stamp), m->pose.pose.position.x, m->pose.pose.position.y,
                   tf2::getYaw(m->pose.pose.orientation), m->twist.twist.linear.x, m->twist.twist.angular.z});
  });
  ros::Subscriber goal_sub = nh.subscribe<geometry_msgs::PoseStamped>(
      "move_base_simple/goal", 1, [&](const geometry_msgs::PoseStampedConstPtr& m) {
        // With a map the goal stays put on the map; otherwise it is held in odom.
        const std::string& frame = core->route_guide() ? map_frame : frame_of_odom;
        geometry_msgs::PoseStamped in_frame = *m;
        if (!m->header.frame_id.empty() && m->header.frame_id != frame) {
          try {
            in_frame = tf_buffer.transform(*m, frame, ros::Duration(0.5));
          } catch (const tf2::TransformException& e) {
            ROS_WARN("hrlnav_controller: goal in frame '%s' cannot be transformed into '%s': %s",
                     m->header.frame_id.c_str(), frame.c_str(), e.what());
            return;
          }
        }
        if (core->route_guide()) {
          core->set_map_goal(in_frame.pose.position.x, in_frame.pose.position.y);
        } else {
          core->set_goal(in_frame.pose.position.x, in_frame.pose.position.y);
        }
        ROS_INFO("hrlnav_controller: new goal (%.2f, %.2f) in %s", in_frame.pose.position.x, in_frame.pose.position.y,
                 frame.c_str());
      });
  ros::Subscriber map_sub;
  ros::Publisher route_pub;
  ros::Publisher waypoint_pub;
  if (core->route_guide()) {
    route_pub = pnh.advertise<nav_msgs::Path>("route", 1, true);
    waypoint_pub = pnh.advertise<geometry_msgs::PointStamped>("waypoint", 1);
    map_sub = nh.subscribe<nav_msgs::OccupancyGrid>("map", 1, [&](const nav_msgs::OccupancyGridConstPtr& m) {
      if (std::abs(tf2::getYaw(m->info.origin.orientation)) > 1e-6) {
        ROS_ERROR(
            "hrlnav_controller: map ignored: its origin is rotated (yaw %.3f); only axis-aligned maps are supported",
            tf2::getYaw(m->info.origin.orientation));
        return;
      }
      if (!m->header.frame_id.empty() && m->header.frame_id != map_frame) {
        ROS_ERROR("hrlnav_controller: map ignored: it is in frame '%s', ~map_frame is '%s'", m->header.frame_id.c_str(),
                  map_frame.c_str());
        return;
      }
      hrlnav::ros_bridge::MapData map;
      map.width = static_cast<int>(m->info.width);
      map.height = static_cast<int>(m->info.height);
      map.resolution = m->info.resolution;
      map.origin_x = m->info.origin.position.x;
      map.origin_y = m->info.origin.position.y;
      map.cells = m->data;
      try {
        core->set_map(map);
        ROS_INFO("hrlnav_controller: map %ux%u at %.3f m", m->info.width, m->info.height, m->info.resolution);
      } catch (const std::exception& e) {
        ROS_ERROR("hrlnav_controller: map ignored: %s", e.what());
      }
    });
  }

  const auto publish_zero = [&] { cmd_pub.publish(geometry_msgs::Twist()); };
  std::string last_reason;
  ros::Timer timer = nh.createTimer(ros::Duration(1.0 / rate_hz), [&](const ros::TimerEvent&) {
    if (core->route_guide()) {
      try {
        const auto t = tf_buffer.lookupTransform(map_frame, frame_of_odom, ros::Time(0));
        core->set_map_to_odom(t.transform.translation.x, t.transform.translation.y, tf2::getYaw(t.transform.rotation));
      } catch (const tf2::TransformException&) {
        core->clear_map_to_odom();  // no localisation: the core stops ("no map pose")
      }
    }
    const auto out = core->update(ros::Time::now().toSec());
    if (out.route_changed) {
      nav_msgs::Path path;
      path.header.frame_id = map_frame;
      path.header.stamp = ros::Time::now();
      for (const auto& [x, y] : out.route) {
        geometry_msgs::PoseStamped p;
        p.header = path.header;
        p.pose.position.x = x;
        p.pose.position.y = y;
        p.pose.orientation.w = 1.0;
        path.poses.push_back(p);
      }
      route_pub.publish(path);
    }
    if (out.has_waypoint) {
      geometry_msgs::PointStamped p;
      p.header.frame_id = map_frame;
      p.header.stamp = ros::Time::now();
      p.point.x = out.waypoint_x;
      p.point.y = out.waypoint_y;
      waypoint_pub.publish(p);
    }
    geometry_msgs::Twist cmd;
    cmd.linear.x = out.v;
    cmd.angular.z = out.w;
    cmd_pub.publish(cmd);
    if (out.shield_intervened) ROS_INFO_THROTTLE(5.0, "hrlnav_controller: the safety shield changed the command");
    if (out.shim_turning) ROS_DEBUG_THROTTLE(5.0, "hrlnav_controller: the rotation shim turns the robot in place");
    if (out.backing_up) ROS_INFO_THROTTLE(5.0, "hrlnav_controller: stuck, backing up");
    if (out.reason != last_reason) {
      std_msgs::String st;
      st.data = out.reason;
      status_pub.publish(st);
      ROS_INFO("hrlnav_controller: %s", out.reason.c_str());
      last_reason = out.reason;
    }
    if (out.explanation.empty()) return;
    std_msgs::Float32MultiArray skill;
    for (std::size_t i = 0; i < out.explanation.size(); ++i) {
      std_msgs::MultiArrayDimension dim;
      dim.label = i < out.explanation_names.size() ? out.explanation_names[i] : "value";
      dim.size = 1;
      dim.stride = 1;
      skill.layout.dim.push_back(dim);
      skill.data.push_back(static_cast<float>(out.explanation[i]));
    }
    skill_pub.publish(skill);
    visualization_msgs::Marker text;
    text.header.frame_id = "base_link";
    text.header.stamp = ros::Time::now();
    text.ns = "hrlnav_skill";
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.pose.position.z = 1.5;
    text.pose.orientation.w = 1.0;
    text.scale.z = 0.3;
    text.color.r = text.color.g = text.color.b = text.color.a = 1.0F;
    std::ostringstream ss;
    ss.precision(2);
    for (std::size_t i = 0; i < out.explanation.size(); ++i) {
      ss << (i < out.explanation_names.size() ? out.explanation_names[i] : "?") << " " << std::fixed
         << out.explanation[i] << "\n";
    }
    text.text = ss.str();
    marker_pub.publish(text);
  });

  while (ros::ok() && g_stop == 0) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  // Shutting down: leave the robot standing.
  timer.stop();
  for (int i = 0; i < 3; ++i) {
    publish_zero();
    ros::WallDuration(0.02).sleep();
  }
  ros::shutdown();
  return 0;
}
