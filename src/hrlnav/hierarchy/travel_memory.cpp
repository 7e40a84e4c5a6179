#include "hrlnav/hierarchy/travel_memory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hrlnav/core/error.hpp"

namespace hrlnav {

void TravelMemoryConfig::validate() const {
  for (std::size_t i = 0; i < lags.size(); ++i) {
    if (lags[i] < 1 || lags[i] > kMaxLag) {
      throw std::invalid_argument("every lag must be a step count in [1, " + std::to_string(kMaxLag) + "]");
    }
    if (i > 0 && lags[i] <= lags[i - 1]) throw std::invalid_argument("lags must be ascending, without repeats");
  }
  if (!(robot.dt > 0.0) || !(robot.v_max > 0.0) || !std::isfinite(robot.rotation_center_offset)) {
    throw std::invalid_argument("needs a positive control period and top speed");
  }
}

nlohmann::json to_json(const TravelMemoryConfig& config) {
  return {{"lags", config.lags},
          {"dt", config.robot.dt},
          {"rotation_center_offset", config.robot.rotation_center_offset},
          {"v_max", config.robot.v_max}};
}

TravelMemoryConfig travel_memory_from_json(const nlohmann::json& j, const std::string& source) {
  const std::string field = "info.travel_memory";
  TravelMemoryConfig config;
  try {
    config.lags = j.at("lags").get<std::vector<int>>();
    config.robot.dt = j.at("dt").get<double>();
    config.robot.rotation_center_offset = j.at("rotation_center_offset").get<double>();
    config.robot.v_max = j.at("v_max").get<double>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(source, field, "needs lags, dt, rotation_center_offset and v_max");
  }
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(source, field, e.what());
  }
  return config;
}

TravelMemory::TravelMemory(TravelMemoryConfig config) : config_(std::move(config)) {
  config_.validate();
  ring_.resize(config_.lags.empty() ? 1 : static_cast<std::size_t>(config_.lags.back()) + 1);
}

void TravelMemory::reset() {
  next_ = 0;
  filled_ = 0;
}

void TravelMemory::push(const Pose2& pose) {
  if (filled_ == 0) first_ = pose;
  ring_[next_] = pose;
  next_ = (next_ + 1) % ring_.size();
  filled_ = std::min(filled_ + 1, ring_.size());
}

void TravelMemory::observe(const Observation& observation, std::span<float> out) {
  if (out.size() != static_cast<std::size_t>(config_.features())) {
    throw std::invalid_argument("TravelMemory::observe: " + std::to_string(config_.features()) +
                                " features expected, got a span of " + std::to_string(out.size()));
  }
  const std::size_t n = ring_.size();
  if (filled_ == 0) {
    push(Pose2{});
  } else {
    push(integrate(ring_[(next_ + n - 1) % n], observation.velocity, config_.robot));
  }
  const Pose2& now = ring_[(next_ + n - 1) % n];
  for (std::size_t i = 0; i < config_.lags.size(); ++i) {
    const auto lag = static_cast<std::size_t>(config_.lags[i]);
    // Slots hold the last `filled_` poses; a lag longer than the episode reads its start.
    const Pose2& then = lag < filled_ ? ring_[(next_ + n - 1 - lag) % n] : first_;
    const Vec2 seen = now.inverse_transform(then.position());
    const double reach = static_cast<double>(lag) * config_.robot.v_max * config_.robot.dt;
    out[2 * i] = static_cast<float>(std::clamp(0.5 * seen.x / reach, -0.5, 0.5));
    out[2 * i + 1] = static_cast<float>(std::clamp(0.5 * seen.y / reach, -0.5, 0.5));
  }
}

nlohmann::json TravelMemory::to_json() const {
  nlohmann::json poses = nlohmann::json::array();
  const std::size_t n = ring_.size();
  // Oldest first, the newest left out (see the header).
  for (std::size_t k = filled_; k > 1; --k) {
    const Pose2& p = ring_[(next_ + n - k) % n];
    poses.push_back({p.x, p.y, p.theta});
  }
  return {{"first", {first_.x, first_.y, first_.theta}}, {"poses", std::move(poses)}};
}

void TravelMemory::restore(const nlohmann::json& state, const std::string& source) {
  const auto pose_of = [](const nlohmann::json& p) {
    const auto v = p.get<std::vector<double>>();
    if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
      throw std::invalid_argument("a pose is [x, y, theta]");
    }
    return Pose2{v[0], v[1], v[2]};
  };
  std::vector<Pose2> poses;
  Pose2 first;
  try {
    for (const auto& p : state.at("poses")) poses.push_back(pose_of(p));
    first = pose_of(state.at("first"));
  } catch (const std::exception&) {
    throw InputError(source, "state.travel_memory", "needs first: [x, y, theta] and poses: a list of them");
  }
  if (poses.size() >= ring_.size()) {
    throw InputError(source, "state.travel_memory",
                     "holds " + std::to_string(poses.size()) + " poses, more than lags up to " +
                         std::to_string(ring_.size() - 1) + " keep");
  }
  reset();
  for (const Pose2& p : poses) push(p);
  if (!poses.empty()) first_ = first;
}

}  // namespace hrlnav
