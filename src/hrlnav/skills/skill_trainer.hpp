#pragma once
// Phase 1 (PAPER.md §4): one SAC network learns the whole family of navigation
// skills. Each episode draws a skill vector from U[0, 0.2]^5; the reward is the
// skill-weighted sum of the environment's terms; the skill is part of the input.
//
// Output folder: checkpoint.pt (resume), policy.pt (deployable actor, the latest),
// policy_best.pt (the actor of the best evaluation so far: success, then fewer
// collisions; its info says which), metrics.csv (one row per epoch),
// learning_curve.png, learning_returns.png.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>

#include "hrlnav/scenario/scenario.hpp"
#include "hrlnav/skills/training_config.hpp"

namespace hrlnav {

class CollectorLink;

struct TrainOptions {
  std::filesystem::path out;
  bool resume = false;
  std::uint64_t seed = 0;
  std::string device = "cpu";
  bool progress = true;
  /// Set (e.g. by SIGINT) to stop: a checkpoint is written and training returns.
  const std::atomic<bool>* stop = nullptr;
  /// Fine-tuning: a fresh run's actor starts from this policy (or checkpoint) of the
  /// same architecture and task; empty: from scratch. Ignored when resuming.
  std::filesystem::path init_policy;
  /// A distributed run's processes (none: this process alone): rank 0 learns and
  /// writes, the others collect for it (collector_link.hpp). Resume with as many.
  const CollectorLink* link = nullptr;
};

struct TrainSummary {
  int epochs_done = 0;
  std::int64_t env_steps = 0;
  std::int64_t updates = 0;
  double wall_time_s = 0;
  double updates_per_s = 0;             ///< during update phases
  double env_steps_per_s = 0;           ///< during collection phases
  double last_eval_success = -1;        ///< -1 if never evaluated
  int best_eval_epoch = 0;              ///< the epoch of policy_best.pt; 0 if never evaluated
  double best_eval_success = -1;        ///< its evaluation's success rate
  std::int64_t replay_transitions = 0;  ///< in the replay buffer at the end (a resumed run's included)
  bool interrupted = false;
  /// A distributed run's learner: the bytes its collectors sent, and the steps in them.
  std::int64_t collector_bytes = 0;
  std::int64_t collector_steps = 0;
};

/// Trains (or resumes) a skill family on `scenario` (usually the training
/// distribution). Throws InputError for a checkpoint that does not fit.
TrainSummary train_skills(const TrainingConfig& config, const Scenario& scenario, const TrainOptions& options);

}  // namespace hrlnav
