#pragma once
// Trains LONG (Long et al. 2018) with PPO on our training distribution: parallel
// environments collect `steps_per_iteration` steps with the current stochastic policy,
// GAE turns LONG's rewards into advantages, PPO updates the policy and value networks,
// and the rollout is dropped (on-policy: nothing is kept between iterations).
//
// Output folder: checkpoint/ (networks, optimisers, generator, metrics; written after
// every iteration), policy.pt (the latest policy, agent spec long:OUT/policy.pt),
// policy_best.pt (the best evaluation's), metrics.csv (a row per iteration),
// learning_curve.png, learning_returns.png. A stop (Ctrl-C) drops the iteration being
// collected; --resume continues from the last completed one with fresh episodes.
#include "hrlnav/baselines/long_config.hpp"
#include "hrlnav/scenario/scenario.hpp"
#include "hrlnav/skills/skill_trainer.hpp"

namespace hrlnav {

/// Trains or resumes (TrainSummary counts iterations as epochs); InputError for a
/// checkpoint that does not fit the config.
TrainSummary train_long(const LongTrainingConfig& config, const Scenario& scenario, const TrainOptions& options);

}  // namespace hrlnav
