#include "bag_reader.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/utils.h>

#include <stdexcept>

namespace hrlnav::ros_bridge {

namespace {
std::string strip_slash(const std::string& t) { return !t.empty() && t.front() == '/' ? t.substr(1) : t; }
}  // namespace

Recording read_bag(const std::string& path, const std::string& scan_topic, const std::string& odom_topic,
                   const std::string& goal_topic) {
  Recording rec;
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(path + ": cannot read the bag: " + e.what());
  }
  try {
    rosbag::View view(bag);
    for (const rosbag::MessageInstance& m : view) {
      const std::string topic = strip_slash(m.getTopic());
      if (topic == strip_slash(scan_topic)) {
        if (auto s = m.instantiate<sensor_msgs::LaserScan>()) {
          LaserScanData d;
          d.stamp = s->header.stamp.isZero() ? m.getTime().toSec() : s->header.stamp.toSec();
          d.angle_min = s->angle_min;
          d.angle_increment = s->angle_increment;
          d.range_min = s->range_min;
          d.range_max = s->range_max;
          d.ranges = s->ranges;
          rec.scans.push_back(std::move(d));
        }
      } else if (topic == strip_slash(odom_topic)) {
        if (auto o = m.instantiate<nav_msgs::Odometry>()) {
          rec.odometry.push_back({o->header.stamp.isZero() ? m.getTime().toSec() : o->header.stamp.toSec(),
                                  o->pose.pose.position.x, o->pose.pose.position.y,
                                  tf2::getYaw(o->pose.pose.orientation), o->twist.twist.linear.x,
                                  o->twist.twist.angular.z});
        }
      } else if (topic == strip_slash(goal_topic)) {
        if (auto g = m.instantiate<geometry_msgs::PoseStamped>())
          rec.goal = std::make_pair(g->pose.position.x, g->pose.position.y);
      }
    }
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(path + ": corrupt bag: " + e.what());
  }
  const auto by_time = [](const auto& a, const auto& b) { return a.stamp < b.stamp; };
  std::stable_sort(rec.scans.begin(), rec.scans.end(), by_time);
  std::stable_sort(rec.odometry.begin(), rec.odometry.end(), by_time);
  return rec;
}

}  // namespace hrlnav::ros_bridge
