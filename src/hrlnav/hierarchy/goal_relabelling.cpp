#include "hrlnav/hierarchy/goal_relabelling.hpp"

#include <numbers>

#include <torch/torch.h>

namespace hrlnav {

torch::Tensor relabel_goal_features(const torch::Tensor& features, const torch::Tensor& pose, const torch::Tensor& goal,
                                    const ObservationEncoding& encoding) {
  const torch::Tensor dx = goal.select(1, 0) - pose.select(1, 0);
  const torch::Tensor dy = goal.select(1, 1) - pose.select(1, 1);
  const torch::Tensor distance = torch::sqrt(dx * dx + dy * dy);
  // Bearing in the robot frame, wrapped to [-pi, pi) as NavEnv reports it.
  const double pi = std::numbers::pi;
  torch::Tensor angle = torch::atan2(dy, dx) - pose.select(1, 2);
  angle = torch::remainder(angle + pi, 2 * pi) - pi;
  torch::Tensor out = features.clone();
  out.select(1, 0).copy_(distance / encoding.goal_distance_scale - 0.5);
  out.select(1, 1).copy_(angle);
  return out;
}

std::pair<torch::Tensor, torch::Tensor> goal_reward(const torch::Tensor& pose, const torch::Tensor& goal, double tolerance) {
  const torch::Tensor dx = goal.select(1, 0) - pose.select(1, 0);
  const torch::Tensor dy = goal.select(1, 1) - pose.select(1, 1);
  const torch::Tensor reached = ((dx * dx + dy * dy) < tolerance * tolerance).to(torch::kFloat);
  return {reached - 1.0, reached};
}

learn::GoalRelabelling goal_relabelling(double ratio, const ObservationEncoding& encoding, double tolerance) {
  learn::GoalRelabelling her;
  her.ratio = ratio;
  her.goal_dim = 2;
  her.relabel_features = [encoding](const torch::Tensor& f, const torch::Tensor& pose, const torch::Tensor& goal) {
    return relabel_goal_features(f, pose, goal, encoding);
  };
  her.reward = [tolerance](const torch::Tensor& pose, const torch::Tensor& goal) { return goal_reward(pose, goal, tolerance); };
  return her;
}

}  // namespace hrlnav
