// hrlnav explain --agent SPEC --bag FILE.bag [--scan-topic T --odom-topic T --goal x,y] --out DIR
// Runs an agent on every scan of a recording and writes its explanation trace.
#include <fmt/core.h>

#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/report/charts.hpp"
#include "hrlnav/report/report.hpp"
#include "hrlnav/ros_bridge/explain.hpp"
#include "option_checks.hpp"

#ifdef HRLNAV_HAVE_ROS
#include "bag_reader.hpp"
#endif

namespace hrlnav::cli {

void add_explain_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("explain", "Run an agent on recorded data (rosbag) and plot its explanation");
  struct Args {
    std::string agent = "dwa";
    std::string bag;
    std::string scan_topic = "scan";
    std::string odom_topic = "odom";
    std::string goal_topic = "move_base_simple/goal";
    std::vector<double> goal;
    std::string out = "explain";
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--agent", args->agent, "agent spec")->capture_default_str();
  cmd->add_option("--bag", args->bag, "rosbag file")->required();
  cmd->add_option("--scan-topic", args->scan_topic, "sensor_msgs/LaserScan topic")->capture_default_str();
  cmd->add_option("--odom-topic", args->odom_topic, "nav_msgs/Odometry topic")->capture_default_str();
  cmd->add_option("--goal-topic", args->goal_topic, "geometry_msgs/PoseStamped goal topic (if --goal is not given)")
      ->capture_default_str();
  cmd->add_option("--goal", args->goal, "goal x,y in the odometry frame")->delimiter(',')->expected(2);
  cmd->add_option("--out", args->out, "output folder: explanation.csv and explanation.png")
      ->check(output_folder())
      ->capture_default_str();
  cmd->callback([args] {
#ifndef HRLNAV_HAVE_ROS
    throw std::runtime_error(
        "hrlnav was built without ROS 1: `explain` needs the rosbag library (scripts/setup installs it)");
#else
    const ros_bridge::Recording rec =
        ros_bridge::read_bag(args->bag, args->scan_topic, args->odom_topic, args->goal_topic);
    std::optional<std::pair<double, double> > goal;
    if (args->goal.size() == 2) goal = std::make_pair(args->goal[0], args->goal[1]);
    const ros_bridge::ExplanationTrace trace = ros_bridge::explain_recording(rec, args->agent, goal);
    std::ostringstream csv;
    csv.precision(8);
    csv << "time_s,v,w,status";
    for (const std::string& n : trace.names) csv << ',' << n;
    csv << '\n';
    for (std::size_t i = 0; i < trace.time_s.size(); ++i) {
      csv << trace.time_s[i] << ',' << trace.v[i] << ',' << trace.w[i] << ',' << trace.reason[i];
      for (const double x : trace.values[i]) csv << ',' << x;
      csv << '\n';
    }
    const std::filesystem::path out = args->out;
    write_file_atomically(out / "explanation.csv", csv.str());
    // The explanation values if the agent has them, else its commands.
    std::vector<std::string> names = trace.names;
    std::vector<std::vector<double> > series;
    if (names.empty()) {
      names = {"v (m/s)", "w (rad/s)"};
      series = {trace.v, trace.w};
    } else {
      series.assign(names.size(), {});
      for (const auto& step : trace.values) {
        for (std::size_t k = 0; k < names.size(); ++k) series[k].push_back(k < step.size() ? step[k] : 0.0);
      }
    }
    plot_series(out / "explanation.png", "Explanation along the recording (" + args->agent + ")", "time (s)",
                trace.time_s, names, series);
    fmt::print("{} scans, {} odometry messages: wrote {}/explanation.csv and explanation.png\n", rec.scans.size(),
               rec.odometry.size(), args->out);
#endif
  });
}

}  // namespace hrlnav::cli
