#pragma once
// Reports from evaluation folders (written by `hrlnav eval`): the paper's Fig. 7
// (success, collision, time, path length per scenario and method), a Markdown table,
// trajectory overlays on the map, and — for agents that explain themselves — the
// mean/std of each explanation value per scenario (Fig. 8) and the values along one
// episode (Fig. 9).
#include <filesystem>
#include <string>
#include <vector>

#include "hrlnav/eval/evaluation.hpp"
#include "hrlnav/geometry/pose.hpp"

namespace hrlnav {

/// What the report needs from one evaluation folder.
struct EvalData {
  std::filesystem::path dir;
  std::string agent;  ///< agent_label() of the spec it ran
  std::string scenario;
  std::string scenario_source;
  int episodes = 0;
  double wall_time_s = 0.0;
  struct Metric {
    double value = 0.0;
    double lo = 0.0;  ///< 95 % interval (rates: Wilson; means: Student t)
    double hi = 0.0;
    double std = 0.0;
    int n = 0;
  };
  Metric success, collision, timeout, time_s, path_length_m, min_gap_m, intrusions;
  /// Crashes with the robot standing still; n = 0 for folders from before the metric.
  Metric collision_while_stopped;
  /// Crashes with a pedestrian (the rest: with the map); n = 0 for folders from before the metric.
  Metric collision_with_pedestrian;
  std::vector<std::string> outcomes;               ///< per episode
  std::vector<std::vector<Vec2>> trajectories;     ///< per episode
  std::vector<std::vector<PoseContext>> contexts;  ///< per episode, per pose (empty in older folders)
  std::vector<std::string> explanation_names;
  std::vector<std::vector<std::vector<double>>> explanations;  ///< per episode, per step
  /// From summary.json, per explanation value over all steps: mean, std, and the share
  /// of steps at a bound of its range (negative where the agent gave no range).
  struct ExplanationStat {
    std::string name;
    double mean = 0.0;
    double std = 0.0;
    double at_bound_share = -1.0;
  };
  std::vector<ExplanationStat> explanation_stats;
};

/// The agent's name in tables and legends: its spec with every file part reduced
/// to the file's stem ("skill:models/skills.pt:safe" -> "skill:skills:safe").
std::string agent_label(const std::string& spec);

/// Reads an evaluation folder; InputError naming the file and field on bad content.
EvalData load_eval_dir(const std::filesystem::path& dir);

struct ReportFiles {
  std::vector<std::filesystem::path> written;
};

/// A line chart of named series over time, as a PNG (e.g. an explanation trace).
void plot_series(const std::filesystem::path& path, const std::string& title, const std::string& x_label,
                 const std::vector<double>& x, const std::vector<std::string>& names,
                 const std::vector<std::vector<double>>& series);

/// Writes the report's files into `out`; returns what was written.
ReportFiles make_report(const std::vector<EvalData>& runs, const std::filesystem::path& out);

}  // namespace hrlnav
