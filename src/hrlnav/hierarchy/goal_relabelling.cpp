#include "hrlnav/hierarchy/goal_relabelling.hpp"

#include <torch/torch.h>

namespace hrlnav {

double step_reward(bool arrived, bool crashed, double crash_cost) {
  return (arrived ? 0.0 : -1.0) - (crashed ? crash_cost : 0.0);
}

std::pair<torch::Tensor, torch::Tensor> goal_reward(const torch::Tensor& pose, const torch::Tensor& goal, double tolerance) {
  const torch::Tensor reached = (goal_distance(pose, goal) < tolerance).to(torch::kFloat);
  return {reached - 1.0, reached};
}

std::pair<torch::Tensor, torch::Tensor> relabelled_goal_reward(const learn::RelabelledTransitions& t, double tolerance) {
  // The stored terminal is the stored arrival, so the stored arrival term is terminal - 1.
  const torch::Tensor goal_free = t.reward - (t.terminal - 1.0);
  auto [reward, terminal] = goal_reward(t.next_achieved, t.goal, tolerance);
  return {reward + goal_free, terminal};
}

learn::GoalRelabelling goal_relabelling(double ratio, const ObservationEncoding& encoding, double tolerance) {
  learn::GoalRelabelling her;
  her.ratio = ratio;
  her.goal_dim = 2;
  her.relabel_features = [encoding](const torch::Tensor& f, const torch::Tensor& pose, const torch::Tensor& goal) {
    return relabel_goal_features(f, pose, goal, encoding);
  };
  her.reward = [tolerance](const learn::RelabelledTransitions& t) { return relabelled_goal_reward(t, tolerance); };
  return her;
}

}  // namespace hrlnav
