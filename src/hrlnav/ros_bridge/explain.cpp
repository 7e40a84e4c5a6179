#include "hrlnav/ros_bridge/explain.hpp"

#include <stdexcept>

namespace hrlnav::ros_bridge {

ExplanationTrace explain_recording(const Recording& rec, const std::string& agent,
                                   std::optional<std::pair<double, double>> goal) {
  if (!goal) goal = rec.goal;
  if (!goal) throw std::invalid_argument("explain: no goal given and none recorded");
  if (rec.scans.empty()) throw std::invalid_argument("explain: the recording has no scans");
  if (rec.odometry.empty()) throw std::invalid_argument("explain: the recording has no odometry");
  ControllerSettings settings;
  settings.agent = agent;
  settings.timeout_s = 1e9;  // replay: data age does not matter
  ControllerCore core(settings);
  core.set_goal(goal->first, goal->second);
  ExplanationTrace trace;
  std::size_t next_odom = 0;
  const double t0 = rec.scans.front().stamp;
  for (const LaserScanData& scan : rec.scans) {
    while (next_odom < rec.odometry.size() && rec.odometry[next_odom].stamp <= scan.stamp) {
      core.on_odom(rec.odometry[next_odom++]);
    }
    if (next_odom == 0) continue;  // no odometry yet
    core.on_scan(scan);
    const ControlOutput out = core.update(scan.stamp);
    if (trace.names.empty()) trace.names = out.explanation_names;
    trace.time_s.push_back(scan.stamp - t0);
    trace.v.push_back(out.v);
    trace.w.push_back(out.w);
    trace.reason.push_back(out.reason);
    trace.values.push_back(out.explanation);
  }
  return trace;
}

}  // namespace hrlnav::ros_bridge
