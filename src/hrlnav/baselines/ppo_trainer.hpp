#pragma once
// Trains a PPO baseline (LONG, GRING) on our training distribution: parallel
// environments collect `steps_per_iteration` steps with the current stochastic policy,
// GAE turns the method's rewards into advantages, PPO updates the policy and value
// networks, and the rollout is dropped (on-policy: nothing is kept between iterations).
// A collision ends an episode, as it does in evaluation.
//
// Output folder: checkpoint/ (networks, optimisers, generator, metrics; written after
// every iteration), policy.pt (the latest policy, agent spec METHOD:OUT/policy.pt),
// policy_best.pt (the best evaluation's), metrics.csv (a row per iteration),
// learning_curve.png, learning_returns.png. A stop (Ctrl-C) drops the iteration being
// collected; --resume continues from the last completed one with fresh episodes.
#include "hrlnav/baselines/baseline_config.hpp"
#include "hrlnav/scenario/scenario.hpp"
#include "hrlnav/skills/skill_trainer.hpp"

namespace hrlnav {

/// Trains or resumes (TrainSummary counts iterations as epochs); InputError for a
/// checkpoint that does not fit the config.
TrainSummary train_baseline(const BaselineTrainingConfig& config, const Scenario& scenario,
                            const TrainOptions& options);

}  // namespace hrlnav
