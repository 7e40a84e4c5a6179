#pragma once
// Evaluating an agent in a scenario: many episodes in parallel, with deterministic
// per-episode seeds (identical results for any number of jobs), the paper's metrics
// and social ones, and the trajectories and explanations for the report.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hrlnav/eval/episode.hpp"
#include "hrlnav/scenario/scenario.hpp"

namespace hrlnav {

/// What surrounded the robot at one pose: the context in which an agent's
/// explanation is read (open space, narrow passage, crowd, near the goal).
struct PoseContext {
  double clearance_m = 0.0;        ///< shortest LiDAR range (to anything)
  double passage_width_m = 0.0;    ///< shortest range to the left + to the right (45-135 deg sectors)
  double pedestrian_gap_m = -1.0;  ///< robot body to the nearest pedestrian's; -1 without pedestrians
  double goal_distance_m = 0.0;
};

struct EpisodeRecord {
  int episode = 0;
  EpisodeResult result;
  double min_pedestrian_distance_m = -1.0;  ///< gap between the robot body and the nearest body; -1 without pedestrians
  int personal_space_intrusions = 0;        ///< times the gap fell below the personal-space radius
  double discomfort_time_s = 0.0;           ///< time with the scan inside the discomfort footprint
  double min_clearance_m = -1.0;            ///< shortest LiDAR range seen (distance to anything)
  /// A crash with the robot standing still (|v| < 0.01 m/s, |w| < 0.01 rad/s on that
  /// step): something, a pedestrian, moved into its collision footprint.
  bool collision_while_stopped = false;
  bool collision_with_pedestrian = false;  ///< the crash was with a pedestrian (else with the map)
  double mean_abs_turn_rad_s = 0.0;        ///< mean |w| commanded: how much the agent turns
  /// Mean cosine of the goal's bearing over the steps: 1 when always facing the
  /// goal, about 0 for an agent that ignores it, -1 driving away.
  double goal_alignment = 0.0;
  std::vector<Pose2> trajectory;                  ///< pose after reset and after every step
  std::vector<PoseContext> context;               ///< per trajectory pose
  std::vector<std::vector<double>> explanations;  ///< per step, if the agent explains
};

struct EvalOptions {
  int episodes = 100;
  std::uint64_t seed = 0;
  int jobs = 1;
  double personal_space_m = 0.5;
  bool progress = true;  ///< progress line on stderr
  /// A global route on the scenario's map guides the agent (see RouteGuide); off:
  /// the paper's protocol, the agent sees only the goal.
  std::optional<RouteGuideConfig> route;
  /// This process runs the episodes k with k % shard_count == shard_index (the others
  /// run elsewhere, e.g. on other MPI ranks); 0 of 1: all of them.
  int shard_index = 0;
  int shard_count = 1;
};

struct EvalRun {
  std::string agent;
  std::string scenario;
  std::string scenario_source;
  int max_steps = 0;  ///< the step limit the episodes ran under (the scenario's, or its override)
  EvalOptions options;
  std::vector<std::string> explanation_names;                  ///< empty if the agent does not explain
  std::optional<std::pair<double, double>> explanation_range;  ///< Explanation::range
  /// The deployment layers it ran behind, as EpisodeResult::layers (settings; the
  /// counters are the episodes').
  std::vector<LayerReport> layers;
  std::vector<EpisodeRecord> episodes;
  double wall_time_s = 0.0;
};

/// Runs the episodes (of its shard); episode k uses derive_seed(options.seed, 0, k) (as
/// `hrlnav sim`), so that where it runs changes nothing.
EvalRun evaluate(const Scenario& scenario, const Agent& agent, const EvalOptions& options);

/// A rate with its 95 % Wilson score interval.
struct Rate {
  double value = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};
Rate wilson_interval(int successes, int n);

/// Mean, sample standard deviation and 95 % confidence interval of the mean.
struct Stat {
  int n = 0;
  double mean = 0.0;
  double std = 0.0;
  double ci95 = 0.0;  ///< half-width (Student t)
};
Stat describe(const std::vector<double>& xs);

struct EvalSummary {
  int episodes = 0;
  Rate success;
  Rate collision;
  Rate timeout;
  Rate collision_while_stopped;    ///< episodes ending in a crash with the robot standing still
  Rate collision_with_pedestrian;  ///< episodes ending in a crash with a pedestrian (the rest: with the map)
  Stat time_s;                     ///< over successes
  Stat path_length_m;              ///< over successes
  Stat min_pedestrian_distance_m;  ///< over episodes with pedestrians
  Stat personal_space_intrusions;
  Stat discomfort_time_s;
  Stat min_clearance_m;
  Stat mean_abs_turn_rad_s;
  Stat goal_alignment;
  std::vector<Stat> explanation;  ///< per explanation value, over all steps
  /// With an explanation range: per value, the share of steps within 1 % of the
  /// range of either bound (a value pinned there does not adapt).
  std::vector<double> explanation_at_bound;
};
EvalSummary summarize(const EvalRun& run);

/// Writes DIR/episodes.csv, DIR/trajectories.csv, DIR/explanations.csv (if any) and
/// DIR/summary.json, each atomically.
void write_eval(const EvalRun& run, const EvalSummary& summary, const std::filesystem::path& dir);

/// The summary as JSON text.
std::string summary_json(const EvalRun& run, const EvalSummary& summary);

}  // namespace hrlnav
