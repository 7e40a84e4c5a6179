// hrlnav_sim: runs a scenario and publishes what a robot would — scan, odom, tf
// (odom -> base_link, map -> odom), the map, pedestrians and the footprint — and
// drives the robot with cmd_vel. Steps in real time (or ~speed times faster), or
// with ~lockstep one step per cmd_vel message, as fast as commands arrive; both
// faster modes publish /clock (run the other nodes with /use_sim_time true).
#include <geometry_msgs/PolygonStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <memory>

#include "hrlnav/ros_bridge/sim_core.hpp"

namespace {

geometry_msgs::Quaternion yaw_quaternion(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0, 0, yaw);
  geometry_msgs::Quaternion out;
  out.x = q.x();
  out.y = q.y();
  out.z = q.z();
  out.w = q.w();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "hrlnav_sim");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  hrlnav::ros_bridge::SimSettings settings;
  int seed = 0;
  double speed = 1.0;
  double cmd_timeout = 0.5;
  bool publish_goal = true;
  bool publish_clock = false;
  bool lockstep = false;
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  pnh.param<std::string>("scenario", settings.scenario, "mall");
  pnh.param("seed", seed, 0);
  pnh.param("end_on_crash", settings.end_on_crash, false);
  pnh.param("reverse_max", settings.reverse_max, 0.0);
  pnh.param("speed", speed, 1.0);
  pnh.param("cmd_timeout", cmd_timeout, 0.5);
  pnh.param("publish_goal", publish_goal, true);
  pnh.param("publish_clock", publish_clock, false);
  pnh.param("lockstep", lockstep, false);
  publish_clock = publish_clock || lockstep || speed != 1.0;
  settings.seed = static_cast<std::uint64_t>(seed);
  if (!(speed > 0.0)) {
    ROS_FATAL("~speed must be positive");
    return 1;
  }
  std::unique_ptr<hrlnav::ros_bridge::SimCore> sim;
  try {
    sim = std::make_unique<hrlnav::ros_bridge::SimCore>(settings);
  } catch (const std::exception& e) {
    ROS_FATAL("hrlnav_sim: %s", e.what());
    return 1;
  }

  ros::Publisher scan_pub = nh.advertise<sensor_msgs::LaserScan>("scan", 5);
  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 5);
  ros::Publisher map_pub = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  ros::Publisher goal_pub = nh.advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 1, true);
  ros::Publisher people_pub = pnh.advertise<visualization_msgs::MarkerArray>("pedestrians", 1);
  ros::Publisher footprint_pub = pnh.advertise<geometry_msgs::PolygonStamped>("footprint", 1);
  ros::Publisher outlines_pub = pnh.advertise<visualization_msgs::MarkerArray>("footprint_outlines", 1);
  ros::Publisher status_pub = pnh.advertise<std_msgs::String>("status", 1, true);
  ros::Publisher clock_pub = nh.advertise<rosgraph_msgs::Clock>("clock", 1);
  tf2_ros::TransformBroadcaster tf_pub;
  tf2_ros::StaticTransformBroadcaster static_tf_pub;

  // The world: map, and map -> odom (the simulated odometry is perfect).
  const hrlnav::ros_bridge::MapData m = sim->map();
  nav_msgs::OccupancyGrid grid;
  grid.header.frame_id = map_frame;
  grid.header.stamp = ros::Time::now();
  grid.info.resolution = static_cast<float>(m.resolution);
  grid.info.width = static_cast<unsigned>(m.width);
  grid.info.height = static_cast<unsigned>(m.height);
  grid.info.origin.position.x = m.origin_x;
  grid.info.origin.position.y = m.origin_y;
  grid.info.origin.orientation.w = 1.0;
  grid.data = m.cells;
  map_pub.publish(grid);
  geometry_msgs::TransformStamped map_to_odom;
  map_to_odom.header.stamp = ros::Time::now();
  map_to_odom.header.frame_id = map_frame;
  map_to_odom.child_frame_id = odom_frame;
  map_to_odom.transform.rotation.w = 1.0;
  static_tf_pub.sendTransform(map_to_odom);
  if (publish_goal) {
    geometry_msgs::PoseStamped goal;
    goal.header.frame_id = map_frame;
    goal.header.stamp = ros::Time::now();
    sim->goal(goal.pose.position.x, goal.pose.position.y);
    goal.pose.orientation.w = 1.0;
    goal_pub.publish(goal);
  }

  std::string last_status;
  const auto publish_state = [&](const ros::Time& now) {
    double x = 0;
    double y = 0;
    double yaw = 0;
    double v = 0;
    double w = 0;
    sim->pose(x, y, yaw);
    sim->velocity(v, w);
    sensor_msgs::LaserScan scan;
    scan.header.stamp = now;
    scan.header.frame_id = base_frame;
    scan.angle_min = sim->scan_angle_min();
    scan.angle_increment = sim->scan_angle_increment();
    scan.angle_max = scan.angle_min + scan.angle_increment * static_cast<float>(sim->scan().size() - 1);
    scan.range_min = 0.0F;
    scan.range_max = sim->scan_range_max();
    scan.scan_time = static_cast<float>(sim->dt());
    scan.ranges = sim->scan();
    scan_pub.publish(scan);
    nav_msgs::Odometry odom;
    odom.header.stamp = now;
    odom.header.frame_id = odom_frame;
    odom.child_frame_id = base_frame;
    odom.pose.pose.position.x = x;
    odom.pose.pose.position.y = y;
    odom.pose.pose.orientation = yaw_quaternion(yaw);
    odom.twist.twist.linear.x = v;
    odom.twist.twist.angular.z = w;
    odom_pub.publish(odom);
    geometry_msgs::TransformStamped t;
    t.header = odom.header;
    t.child_frame_id = base_frame;
    t.transform.translation.x = x;
    t.transform.translation.y = y;
    t.transform.rotation = odom.pose.pose.orientation;
    tf_pub.sendTransform(t);
    visualization_msgs::MarkerArray people;
    int id = 0;
    for (const auto& p : sim->pedestrians()) {
      visualization_msgs::Marker mk;
      mk.header.frame_id = map_frame;
      mk.header.stamp = now;
      mk.ns = "pedestrians";
      mk.id = id++;
      mk.type = visualization_msgs::Marker::CYLINDER;
      mk.pose.position.x = p.x;
      mk.pose.position.y = p.y;
      mk.pose.position.z = 0.85;
      mk.pose.orientation.w = 1.0;
      mk.scale.x = mk.scale.y = 2.0 * p.radius;
      mk.scale.z = 1.7;
      mk.color.r = 0.6F;
      mk.color.g = 0.2F;
      mk.color.b = 0.7F;
      mk.color.a = 0.9F;
      mk.lifetime = ros::Duration(1.0);
      people.markers.push_back(mk);
    }
    people_pub.publish(people);
    geometry_msgs::PolygonStamped fp;
    fp.header.stamp = now;
    fp.header.frame_id = base_frame;
    for (const auto& [cx, cy] : sim->footprint()) {
      geometry_msgs::Point32 pt;
      pt.x = static_cast<float>(cx);
      pt.y = static_cast<float>(cy);
      fp.polygon.points.push_back(pt);
    }
    footprint_pub.publish(fp);
    // The collision (red) and discomfort (yellow) outlines around the body.
    visualization_msgs::MarkerArray outlines;
    const char* names[] = {"collision", "discomfort"};
    for (int k = 0; k < 2; ++k) {
      visualization_msgs::Marker line;
      line.header = fp.header;
      line.ns = names[k];
      line.id = k;
      line.type = visualization_msgs::Marker::LINE_STRIP;
      line.pose.orientation.w = 1.0;
      line.scale.x = 0.03;
      line.color.r = 1.0F;
      line.color.g = k == 0 ? 0.1F : 0.8F;
      line.color.a = 1.0F;
      auto corners = sim->footprint(names[k]);
      corners.push_back(corners.front());
      for (const auto& [cx, cy] : corners) {
        geometry_msgs::Point pt;
        pt.x = cx;
        pt.y = cy;
        line.points.push_back(pt);
      }
      outlines.markers.push_back(line);
    }
    outlines_pub.publish(outlines);
    if (sim->status() != last_status) {
      last_status = sim->status();
      std_msgs::String st;
      st.data = last_status;
      status_pub.publish(st);
      ROS_INFO("hrlnav_sim: %s (t = %.1f s)", last_status.c_str(), sim->time());
    }
  };

  double sim_time = 0.0;
  const auto advance = [&](double v, double w) {
    sim->step(v, w);
    sim_time += sim->dt();
    if (publish_clock) {
      rosgraph_msgs::Clock clock;
      clock.clock = ros::Time(sim_time);
      clock_pub.publish(clock);
    }
    publish_state(publish_clock ? ros::Time(sim_time) : ros::Time::now());
  };
  if (publish_clock) {
    rosgraph_msgs::Clock clock;
    clock.clock = ros::Time(0.0);
    clock_pub.publish(clock);
  }
  publish_state(publish_clock ? ros::Time(0.0) : ros::Time::now());

  geometry_msgs::Twist command;
  ros::WallTime command_time;
  ros::Subscriber cmd_sub =
      nh.subscribe<geometry_msgs::Twist>("cmd_vel", 1, [&](const geometry_msgs::TwistConstPtr& c) {
        command = *c;
        command_time = ros::WallTime::now();
        if (lockstep) advance(command.linear.x, command.angular.z);  // one step per command
      });
  const auto fresh = [&] {
    return !command_time.isZero() && (ros::WallTime::now() - command_time).toSec() <= cmd_timeout;
  };
  // Real time (or faster): step on a wall-clock timer with the latest command; a base
  // that hears nothing for cmd_timeout stops, as real robot bases do. In lockstep the
  // timer only keeps the world going (robot standing) while no commands come.
  ros::WallTimer timer = nh.createWallTimer(ros::WallDuration(lockstep ? cmd_timeout : sim->dt() / speed),
                                            [&](const ros::WallTimerEvent&) {
                                              if (lockstep && fresh()) return;
                                              const bool drive = !lockstep && fresh();
                                              advance(drive ? command.linear.x : 0.0, drive ? command.angular.z : 0.0);
                                            });
  ros::spin();
  return 0;
}
