#include "hrlnav/hierarchy/goal_relabelling.hpp"

#include <torch/torch.h>

namespace hrlnav {

double step_reward(bool arrived, bool crashed, double crash_cost) {
  return (arrived ? 0.0 : -1.0) - (crashed ? crash_cost : 0.0);
}

std::pair<torch::Tensor, torch::Tensor> goal_reward(const torch::Tensor& pose, const torch::Tensor& goal,
                                                    double tolerance) {
  const torch::Tensor reached = (goal_distance(pose, goal) < tolerance).to(torch::kFloat);
  return {reached - 1.0, reached};
}

std::pair<torch::Tensor, torch::Tensor> relabelled_goal_reward(const learn::RelabelledTransitions& t, double tolerance,
                                                               const CrashRule& rule) {
  const torch::Tensor stored_end = t.terminal > 0.5;
  torch::Tensor arrived = stored_end;
  if (rule.ends)
    arrived = stored_end.logical_and(t.reward > -rule.cost - 0.5);  // not -1 - cost: no crash short of the goal
  const torch::Tensor goal_free = t.reward - (arrived.to(torch::kFloat) - 1.0);  // -cost where it crashed, else 0
  auto [reward, terminal] = goal_reward(t.next_achieved, t.goal, tolerance);
  if (rule.ends) terminal = terminal.logical_or(goal_free < -0.5 * rule.cost).to(torch::kFloat);
  return {reward + goal_free, terminal};
}

learn::GoalRelabelling goal_relabelling(double ratio, const ObservationEncoding& encoding, double tolerance,
                                        const CrashRule& rule) {
  learn::GoalRelabelling her;
  her.ratio = ratio;
  her.goal_dim = 2;
  her.relabel_features = [encoding](const torch::Tensor& f, const torch::Tensor& pose, const torch::Tensor& goal) {
    return relabel_goal_features(f, pose, goal, encoding);
  };
  her.reward = [tolerance, rule](const learn::RelabelledTransitions& t) {
    return relabelled_goal_reward(t, tolerance, rule);
  };
  return her;
}

}  // namespace hrlnav
