#include "hrlnav/hierarchy/goal_relabelling.hpp"

#include <torch/torch.h>

namespace hrlnav {

std::pair<torch::Tensor, torch::Tensor> goal_reward(const torch::Tensor& pose, const torch::Tensor& goal, double tolerance) {
  const torch::Tensor reached = (goal_distance(pose, goal) < tolerance).to(torch::kFloat);
  return {reached - 1.0, reached};
}

learn::GoalRelabelling goal_relabelling(double ratio, const ObservationEncoding& encoding, double tolerance) {
  learn::GoalRelabelling her;
  her.ratio = ratio;
  her.goal_dim = 2;
  her.relabel_features = [encoding](const torch::Tensor& f, const torch::Tensor& pose, const torch::Tensor& goal) {
    return relabel_goal_features(f, pose, goal, encoding);
  };
  her.reward = [tolerance](const learn::RelabelledTransitions& t) { return goal_reward(t.next_achieved, t.goal, tolerance); };
  return her;
}

}  // namespace hrlnav
