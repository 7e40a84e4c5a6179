// Checks for the ROS integration test (ros/test/integration_test.sh):
//   ros_check reach GX GY TOLERANCE TIMEOUT   odometry comes within TOLERANCE of the goal
//   ros_check stop LATENCY TIMEOUT            after the last scan, cmd_vel is zero within LATENCY s
//   ros_check goal X Y                        publishes a goal (odom frame) and waits for it to arrive
//   ros_check robust SECONDS                  odd scans (NaN/inf, 1081 rays over 270 deg) give finite,
//                                             bounded, non-zero commands
//   ros_check route GX GY DETOUR TIMEOUT      the controller publishes a route (map frame) that ends at
//                                             the goal and is at least DETOUR m longer than the straight line
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace {

int reach(double gx, double gy, double tol, double timeout) {
  ros::NodeHandle nh;
  double best = std::numeric_limits<double>::infinity();
  bool done = false;
  ros::Subscriber sub = nh.subscribe<nav_msgs::Odometry>("odom", 10, [&](const nav_msgs::OdometryConstPtr& o) {
    const double d = std::hypot(o->pose.pose.position.x - gx, o->pose.pose.position.y - gy);
    best = std::min(best, d);
    done = done || d < tol;
  });
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && !done && ros::WallTime::now() < end) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  std::printf("reach: closest %.2f m to (%.2f, %.2f): %s\n", best, gx, gy, done ? "reached" : "NOT reached");
  return done ? 0 : 1;
}

int stop(double latency, double timeout) {
  ros::NodeHandle nh;
  ros::WallTime last_scan;
  ros::WallTime first_zero_after;
  bool driving_seen = false;
  ros::Subscriber scan = nh.subscribe<sensor_msgs::LaserScan>("scan", 10, [&](const sensor_msgs::LaserScanConstPtr&) {
    last_scan = ros::WallTime::now();
    first_zero_after = ros::WallTime();
  });
  ros::Subscriber cmd = nh.subscribe<geometry_msgs::Twist>("cmd_vel", 10, [&](const geometry_msgs::TwistConstPtr& c) {
    const bool zero = c->linear.x == 0.0 && c->angular.z == 0.0;
    if (!zero) driving_seen = true;
    if (zero && !last_scan.isZero() && first_zero_after.isZero()) first_zero_after = ros::WallTime::now();
    if (!zero) first_zero_after = ros::WallTime();
  });
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
    // Scans stopped for a while and the controller has been stopped since.
    if (!last_scan.isZero() && (ros::WallTime::now() - last_scan).toSec() > latency + 1.0) break;
  }
  if (last_scan.isZero() || first_zero_after.isZero()) {
    std::printf("stop: no scan, or no zero command after the last scan\n");
    return 1;
  }
  const double dt = (first_zero_after - last_scan).toSec();
  std::printf("stop: cmd_vel zero %.3f s after the last scan (limit %.3f s), driving before: %s\n", dt, latency,
              driving_seen ? "yes" : "no");
  return dt <= latency && driving_seen ? 0 : 1;
}

int goal(double x, double y) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 1, true);
  // A controller starting on a busy machine (training beside the tests) took over 5 s to subscribe.
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20.0);
  while (ros::ok() && pub.getNumSubscribers() == 0 && ros::WallTime::now() < end) ros::WallDuration(0.02).sleep();
  geometry_msgs::PoseStamped g;
  g.header.frame_id = "odom";
  g.header.stamp = ros::Time::now();
  g.pose.position.x = x;
  g.pose.position.y = y;
  g.pose.orientation.w = 1.0;
  pub.publish(g);
  ros::WallDuration(0.5).sleep();  // latched: let subscribers receive it
  std::printf("goal: (%.2f, %.2f) sent to %u subscriber(s)\n", x, y, pub.getNumSubscribers());
  return pub.getNumSubscribers() > 0 ? 0 : 1;
}

int robust(double seconds) {
  ros::NodeHandle nh;
  ros::Publisher scan_pub = nh.advertise<sensor_msgs::LaserScan>("scan", 1);
  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 1);
  int commands = 0;
  int moving = 0;
  bool bad = false;
  ros::Subscriber cmd = nh.subscribe<geometry_msgs::Twist>("cmd_vel", 10, [&](const geometry_msgs::TwistConstPtr& c) {
    ++commands;
    if (!std::isfinite(c->linear.x) || !std::isfinite(c->angular.z) || c->linear.x < 0.0 || c->linear.x > 0.5 + 1e-9 ||
        std::abs(c->angular.z) > 0.64 + 1e-9) {
      bad = true;
    }
    if (c->linear.x != 0.0 || c->angular.z != 0.0) ++moving;
  });
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  ros::WallTime next_pub;
  while (ros::ok() && ros::WallTime::now() < end) {
    if (ros::WallTime::now() >= next_pub) {
      sensor_msgs::LaserScan s;
      s.header.stamp = ros::Time::now();
      s.header.frame_id = "base_link";
      s.angle_min = static_cast<float>(-0.75 * M_PI);
      s.angle_increment = static_cast<float>(1.5 * M_PI / 1080);
      s.angle_max = static_cast<float>(0.75 * M_PI);
      s.range_min = 0.1F;
      s.range_max = 20.0F;
      s.ranges.assign(1081, 6.0F);
      for (std::size_t i = 0; i < s.ranges.size(); i += 5) s.ranges[i] = std::numeric_limits<float>::quiet_NaN();
      for (std::size_t i = 2; i < s.ranges.size(); i += 9) s.ranges[i] = std::numeric_limits<float>::infinity();
      scan_pub.publish(s);
      nav_msgs::Odometry o;
      o.header.stamp = ros::Time::now();
      o.header.frame_id = "odom";
      o.pose.pose.orientation.w = 1.0;
      odom_pub.publish(o);
      next_pub = ros::WallTime::now() + ros::WallDuration(0.1);
    }
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  std::printf("robust: %d commands, %d moving, %s\n", commands, moving,
              bad ? "SOME NaN/out of limits" : "all finite and bounded");
  return !bad && commands > 5 && moving > 0 ? 0 : 1;
}

int route(double gx, double gy, double detour, double timeout) {
  ros::NodeHandle nh;
  nav_msgs::Path path;
  bool got = false;
  ros::Subscriber sub =
      nh.subscribe<nav_msgs::Path>("hrlnav_controller/route", 1, [&](const nav_msgs::PathConstPtr& p) {
        path = *p;
        got = true;
      });
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && !got && ros::WallTime::now() < end) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  if (!got || path.poses.empty()) {
    std::printf("route: none received\n");
    return 1;
  }
  double length = 0.0;
  for (std::size_t i = 1; i < path.poses.size(); ++i) {
    length += std::hypot(path.poses[i].pose.position.x - path.poses[i - 1].pose.position.x,
                         path.poses[i].pose.position.y - path.poses[i - 1].pose.position.y);
  }
  const auto& first = path.poses.front().pose.position;
  const auto& last = path.poses.back().pose.position;
  const double straight = std::hypot(last.x - first.x, last.y - first.y);
  const double miss = std::hypot(last.x - gx, last.y - gy);
  std::printf("route: %zu poses in '%s', %.1f m long (straight line %.1f m), ends %.2f m from the goal\n",
              path.poses.size(), path.header.frame_id.c_str(), length, straight, miss);
  return path.header.frame_id == "map" && miss < 0.01 && length >= straight + detour ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "hrlnav_ros_check", ros::init_options::AnonymousName);
  if (argc < 2) return 2;
  const std::string mode = argv[1];
  if (mode == "reach" && argc == 6)
    return reach(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5]));
  if (mode == "stop" && argc == 4) return stop(std::atof(argv[2]), std::atof(argv[3]));
  if (mode == "goal" && argc == 4) return goal(std::atof(argv[2]), std::atof(argv[3]));
  if (mode == "robust" && argc == 3) return robust(std::atof(argv[2]));
  if (mode == "route" && argc == 6)
    return route(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5]));
  std::fprintf(stderr, "usage: see the comment at the top of ros_check.cpp\n");
  return 2;
}
