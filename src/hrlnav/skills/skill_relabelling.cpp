#include "hrlnav/skills/skill_relabelling.hpp"

#include <numbers>

#include <torch/torch.h>

namespace hrlnav {

torch::Tensor goal_distance(const torch::Tensor& pose, const torch::Tensor& goal) {
  const torch::Tensor dx = goal.select(1, 0) - pose.select(1, 0);
  const torch::Tensor dy = goal.select(1, 1) - pose.select(1, 1);
  return torch::sqrt(dx * dx + dy * dy);
}

void encode_achieved_pose(const Pose2& pose, std::span<float> out) {
  out[0] = static_cast<float>(pose.x);
  out[1] = static_cast<float>(pose.y);
  out[2] = static_cast<float>(pose.theta);
}

void encode_achieved_pose_and_goal_distance(const Pose2& pose, double goal_distance, std::span<float> out) {
  encode_achieved_pose(pose, out.first(3));
  out[3] = static_cast<float>(goal_distance);
}

torch::Tensor relabel_goal_features(const torch::Tensor& features, const torch::Tensor& pose, const torch::Tensor& goal,
                                    const ObservationEncoding& encoding) {
  const torch::Tensor dx = goal.select(1, 0) - pose.select(1, 0);
  const torch::Tensor dy = goal.select(1, 1) - pose.select(1, 1);
  // Bearing in the robot frame, wrapped to [-pi, pi) as NavEnv reports it.
  const double pi = std::numbers::pi;
  torch::Tensor angle = torch::atan2(dy, dx) - pose.select(1, 2);
  angle = torch::remainder(angle + pi, 2 * pi) - pi;
  torch::Tensor out = features.clone();
  const torch::Tensor distance = goal_distance(pose, goal).clamp_max(encoding.goal_distance_limit());
  out.select(1, 0).copy_(distance / encoding.goal_distance_scale - 0.5);
  out.select(1, 1).copy_(angle);
  return out;
}

std::pair<torch::Tensor, torch::Tensor> relabelled_skill_reward(const learn::RelabelledTransitions& t,
                                                                const SkillRewardTerms& terms) {
  const auto k = ObservationEncoding::kBaseFeatures;
  // Skill weights back from their [-0.5, 0.5] encoding.
  const torch::Tensor w_progress = (t.features.select(1, k + 1) + 0.5) * kSkillWeightMax;
  const torch::Tensor w_forward = (t.features.select(1, k + 2) + 0.5) * kSkillWeightMax;
  const torch::Tensor arrival_value = 1.0 + w_forward * terms.arrival_credit;

  // The stored step's goal terms, from the distances to its own goal.
  TORCH_CHECK(t.achieved.size(1) >= kSkillAchievedDim, "phase-1 relabelling needs the achieved goal distance");
  const torch::Tensor old_before = t.achieved.select(1, 3);
  const torch::Tensor old_after = t.next_achieved.select(1, 3);
  const torch::Tensor old_success = (t.terminal > 0.5).logical_and(old_after < terms.goal_tolerance);
  const torch::Tensor crashed = (t.terminal > 0.5).logical_and(old_success.logical_not());
  // The same terms towards the new goal, from the poses.
  const torch::Tensor new_after = goal_distance(t.next_achieved, t.goal);
  // A crash is never an arrival: a crash step's "future" goal is the very pose it crashed
  // at, so without this every relabelled crash would be paid as an arrival.
  const torch::Tensor new_success = (new_after < terms.goal_tolerance).logical_and(crashed.logical_not());
  const torch::Tensor new_progress = goal_distance(t.achieved, t.goal) - new_after;

  const torch::Tensor delta = w_progress * (new_progress - (old_before - old_after)) +
                              arrival_value * (new_success.to(torch::kFloat) - old_success.to(torch::kFloat));
  return {t.reward + terms.reward_scale * delta, new_success.logical_or(crashed).to(torch::kFloat)};
}

learn::GoalRelabelling skill_relabelling(double ratio, const ObservationEncoding& encoding,
                                         const SkillRewardTerms& terms) {
  learn::GoalRelabelling her;
  her.ratio = ratio;
  her.goal_dim = 2;
  her.relabel_features = [encoding](const torch::Tensor& f, const torch::Tensor& pose, const torch::Tensor& goal) {
    return relabel_goal_features(f, pose, goal, encoding);
  };
  her.reward = [terms](const learn::RelabelledTransitions& t) { return relabelled_skill_reward(t, terms); };
  return her;
}

}  // namespace hrlnav
