#pragma once
// Hindsight goal relabelling for navigation transitions. The goal features are
// recomputed from the robot's pose; for phase 1 the reward keeps the terms that do
// not depend on the goal (crash, forward, rotation, discomfort) and recomputes the
// two that do (progress towards the goal, arrival). An extension of the paper,
// which relabels no low-level goals: off in the reference preset.
#include <span>

#include <torch/types.h>

#include "hrlnav/geometry/pose.hpp"
#include "hrlnav/learn/replay_buffer.hpp"
#include "hrlnav/skills/observation_encoding.hpp"

namespace hrlnav {

/// An observation's achieved goal as relabelling reads it: the robot's pose
/// (x, y, heading) into `out` [3].
void encode_achieved_pose(const Pose2& pose, std::span<float> out);

/// Phase 1's achieved vector: the pose, then the distance to the episode's own goal
/// (the goal feature is clipped, so the distance cannot be read back from it), into `out` [4].
void encode_achieved_pose_and_goal_distance(const Pose2& pose, double goal_distance, std::span<float> out);
inline constexpr int kSkillAchievedDim = 4;

/// Distance [n] from robots at `pose` [n, >= 2] (x, y first) to goals [n, 2].
torch::Tensor goal_distance(const torch::Tensor& pose, const torch::Tensor& goal);

/// Rewrites the goal features (distance and heading, encoded as `encoding` does)
/// of features [n, D] for robots at `pose` [n, 3] (x, y, heading) and goals [n, 2].
torch::Tensor relabel_goal_features(const torch::Tensor& features, const torch::Tensor& pose, const torch::Tensor& goal,
                                    const ObservationEncoding& encoding);

/// How skill_reward() scored the stored transitions, to undo and redo its goal terms.
struct SkillRewardTerms {
  double reward_scale = 15.0;
  double arrival_credit = 0.0;  ///< as SkillTask passes it to skill_reward()
  double goal_tolerance = 0.5;  ///< m
};

/// (reward, terminal) [n] of phase-1 transitions under new goals: the stored
/// reward minus its progress and arrival terms plus those towards the new goal;
/// terminal where the new goal is reached or the stored step crashed (a step that
/// crashed is never an arrival, wherever the new goal lies). The skill
/// is read back from the features, the original goal distance from the achieved
/// vectors [n, 4] (encode_achieved_pose_and_goal_distance).
std::pair<torch::Tensor, torch::Tensor> relabelled_skill_reward(const learn::RelabelledTransitions& t,
                                                                const SkillRewardTerms& terms);

/// The phase-1 relabelling setup for the learning core's replay buffer (achieved
/// goal: the robot's pose x, y, heading and its distance to the episode's goal).
learn::GoalRelabelling skill_relabelling(double ratio, const ObservationEncoding& encoding,
                                         const SkillRewardTerms& terms);

}  // namespace hrlnav
