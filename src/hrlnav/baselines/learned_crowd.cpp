#include "hrlnav/baselines/learned_crowd.hpp"

#include <algorithm>
#include <cmath>

#include <torch/torch.h>

#include "hrlnav/baselines/baseline_agent.hpp"
#include "hrlnav/core/install_paths.hpp"

namespace hrlnav {

namespace {

LongMethod long_method_of(const learn::Policy& policy) {
  // The policy's own ray count: people sense as the network was trained to see.
  const std::unique_ptr<BaselineMethod> method = baseline_method_of("long", policy, policy.observation().signal_length);
  return *dynamic_cast<const LongMethod*>(method.get());
}

LidarConfig person_lidar(const learn::Policy& policy, const LongMethod& method) {
  LidarConfig lidar;
  lidar.rays = policy.observation().signal_length;
  lidar.max_range = method.settings().encoding.scan_clip;  // farther reads as the clip anyway
  return lidar;
}

}  // namespace

LearnedCrowd::LearnedCrowd(std::shared_ptr<const learn::Policy> policy)
    : policy_(std::move(policy)),
      method_(long_method_of(*policy_)),
      lidar_(person_lidar(*policy_, method_)),
      scan_(static_cast<std::size_t>(lidar_.rays())) {}

LearnedCrowd::LearnedCrowd(const LearnedCrowd& other)
    : CrowdModel(other), policy_(other.policy_), method_(other.method_), lidar_(other.lidar_), scan_(other.scan_) {
  for (const Person& p : other.people_) people_.push_back({p.inputs->clone(), p.last});
}

std::vector<Vec2> LearnedCrowd::velocities(const std::vector<CrowdAgent>& agents, const CrowdContext& context) {
  const auto n = static_cast<std::int64_t>(agents.size());
  std::vector<Vec2> out(agents.size());
  if (n == 0 || context.caster == nullptr) return out;
  const bool fresh = people_.size() != agents.size();
  if (fresh) {
    people_.clear();
    for (std::int64_t i = 0; i < n; ++i) people_.push_back({method_.inputs(lidar_.rays()), Twist{}});
  }
  const learn::ObservationShape shape = policy_->observation();
  const std::int64_t width = static_cast<std::int64_t>(shape.signal_channels) * shape.signal_length;
  torch::Tensor signal = torch::empty({n, width});
  torch::Tensor features = torch::empty({n, shape.feature_dim});
  for (std::int64_t i = 0; i < n; ++i) {
    const CrowdAgent& a = agents[static_cast<std::size_t>(i)];
    // Everyone but this person, and the robot.
    others_.clear();
    for (std::size_t j = 0; j < context.bodies.size(); ++j) {
      if (static_cast<std::int64_t>(j) != i) others_.push_back(context.bodies[j]);
    }
    if (context.robot) others_.push_back(*context.robot);
    const Pose2 pose{a.position.x, a.position.y, a.heading};
    lidar_.scan(*context.caster, pose, {{}, others_}, scan_);
    Person& person = people_[static_cast<std::size_t>(i)];
    Observation obs;
    obs.scan = scan_;
    obs.velocity = person.last;
    aim_at(obs, pose, a.waypoint.value_or(a.position));
    if (fresh) {
      person.inputs->begin(obs);
    } else {
      person.inputs->observe(obs);
    }
    person.inputs->write(
        {signal.data_ptr<float>() + i * width, static_cast<std::size_t>(width)},
        {features.data_ptr<float>() + i * shape.feature_dim, static_cast<std::size_t>(shape.feature_dim)});
  }
  const torch::Tensor actions = policy_->act(signal, features).contiguous();
  const float* act = actions.data_ptr<float>();
  const ObservationEncoding& encoding = method_.settings().encoding;
  for (std::int64_t i = 0; i < n; ++i) {
    const CrowdAgent& a = agents[static_cast<std::size_t>(i)];
    Person& person = people_[static_cast<std::size_t>(i)];
    person.last = encoding.action_to_twist(act[2 * i], act[2 * i + 1]);
    if (!a.waypoint) {  // nowhere to go: stand
      out[static_cast<std::size_t>(i)] = {};
      continue;
    }
    const double share = std::clamp(person.last.v / encoding.robot.v_max, 0.0, 1.0);
    const double heading = a.heading + person.last.w * context.dt;
    out[static_cast<std::size_t>(i)] = Vec2{std::cos(heading), std::sin(heading)} * (share * a.max_speed);
  }
  return out;
}

void register_learned_crowd() {
  register_crowd_model("learned", [](const std::string& file) -> std::unique_ptr<CrowdModel> {
    // People's actions need not be float32-exact: bfloat16 where the CPU runs it natively.
    auto policy = std::make_shared<const learn::Policy>(
        learn::Policy::load(installed_or_given(file), torch::kCPU, learn::native_precision()));
    return std::make_unique<LearnedCrowd>(std::move(policy));
  });
}

}  // namespace hrlnav
