#pragma once
// Phase 2's goal task for hindsight relabelling (PAPER.md §5): the achieved goal
// of an observation is the robot's pose (x, y, heading); a goal is a position.
// Reward 0 on arrival (within the goal tolerance), -1 otherwise; only arrival
// ends the task.
#include <torch/types.h>

#include "hrlnav/learn/replay_buffer.hpp"
#include "hrlnav/skills/observation_encoding.hpp"
#include "hrlnav/skills/skill_relabelling.hpp"  // goal_distance, relabel_goal_features

namespace hrlnav {

/// (reward, terminal) [n] for robots at `pose` [n, 3] and goals [n, 2].
std::pair<torch::Tensor, torch::Tensor> goal_reward(const torch::Tensor& pose, const torch::Tensor& goal, double tolerance);

/// The relabelling setup for the learning core's replay buffer.
learn::GoalRelabelling goal_relabelling(double ratio, const ObservationEncoding& encoding, double tolerance);

}  // namespace hrlnav
