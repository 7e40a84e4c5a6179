#pragma once
// Phase 2's goal task for hindsight relabelling (PAPER.md §5): the achieved goal
// of an observation is the robot's pose (x, y, heading); a goal is a position.
// Reward 0 on arrival (within the goal tolerance), -1 otherwise, minus an
// optional crash cost (an extension; 0 in the reference). Arrival ends the task;
// so does a crash where the crash rule says so (an extension: the reference puts
// the robot back and goes on).
#include <torch/types.h>

#include "hrlnav/learn/replay_buffer.hpp"
#include "hrlnav/skills/observation_encoding.hpp"
#include "hrlnav/skills/skill_relabelling.hpp"  // goal_distance, relabel_goal_features

namespace hrlnav {

/// How phase 2 prices a crash.
struct CrashRule {
  double cost = 0.0;  ///< paid on top of the step's -1
  bool ends = false;  ///< the crash ends the episode (then cost >= 1, see relabelled_goal_reward)
};

/// The reward of one high-level step.
double step_reward(bool arrived, bool crashed, double crash_cost);

/// (reward, terminal) [n] for robots at `pose` [n, 3] and goals [n, 2], crash cost aside.
std::pair<torch::Tensor, torch::Tensor> goal_reward(const torch::Tensor& pose, const torch::Tensor& goal,
                                                    double tolerance);

/// (reward, terminal) [n] of stored transitions under their new goals: goal_reward()
/// plus the part of the stored reward that does not depend on the goal (the crash
/// cost), and terminal where a crash ended the stored episode. The buffer keeps no
/// crash flag, so it is read off the stored reward: with `rule.ends`, a terminal step
/// paying -1 - cost crashed short of its goal, one paying -cost crashed on arrival;
/// the two differ from an arrival (0) only while the cost is at least 1.
std::pair<torch::Tensor, torch::Tensor> relabelled_goal_reward(const learn::RelabelledTransitions& t, double tolerance,
                                                               const CrashRule& rule = {});

/// The relabelling setup for the learning core's replay buffer.
learn::GoalRelabelling goal_relabelling(double ratio, const ObservationEncoding& encoding, double tolerance,
                                        const CrashRule& rule = {});

}  // namespace hrlnav
