#pragma once
// The interface every navigation policy implements (DWA, learned skills, the
// hierarchical agent, simple references): from what a real robot has — the scan,
// its velocity, the goal in its own frame — to a velocity command.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hrlnav/core/layer_report.hpp"
#include "hrlnav/sim/nav_env.hpp"

namespace hrlnav {

/// Why the agent acted as it did, step by step (e.g. the skill vector), with names.
struct Explanation {
  std::vector<std::string> names;
  std::vector<double> values;
  /// The range every value lies in, if it has one (the skill vector: [0, 0.2]), so
  /// that results can tell a value pinned at a bound from one that adapts.
  std::optional<std::pair<double, double>> range;
};

class Agent {
 public:
  virtual ~Agent() = default;
  /// The spec string that recreates this agent.
  virtual std::string spec() const = 0;
  /// Called at the start of every episode; agents with randomness seed it from here.
  virtual void reset(std::uint64_t seed) { (void)seed; }
  virtual Twist act(const Observation& observation) = 0;
  /// The explanation of the last act(), if the agent has one.
  virtual std::optional<Explanation> explanation() const { return std::nullopt; }
  /// An independent copy (parallel evaluation runs one per worker).
  virtual std::unique_ptr<Agent> clone() const = 0;
  /// The agent this one wraps (a shield, a shim), or null.
  virtual const Agent* wrapped() const noexcept { return nullptr; }
};

/// An agent in front of another (a deployment layer: shield, shim, recovery): the
/// wrapped agent names it and explains its steps, and a copy clones the wrapped agent.
class AgentLayer : public Agent {
 public:
  std::string spec() const override { return inner_->spec(); }
  std::optional<Explanation> explanation() const override { return inner_->explanation(); }
  const Agent* wrapped() const noexcept override { return inner_.get(); }
  /// Its name, label, settings and counters since reset(), for results.
  virtual LayerReport report() const = 0;

 protected:
  /// Throws std::invalid_argument naming `layer` if `agent` is null.
  AgentLayer(std::unique_ptr<Agent> agent, const std::string& layer);
  AgentLayer(const AgentLayer& other) : Agent(other), inner_(other.inner_->clone()) {}
  AgentLayer& operator=(const AgentLayer&) = delete;
  Agent& inner() noexcept { return *inner_; }

 private:
  std::unique_ptr<Agent> inner_;
};

/// `agent` itself or the first agent it wraps, directly or not, that is a `Layer`; null if none.
template <class Layer>
const Layer* find_layer(const Agent& agent) {
  for (const Agent* a = &agent; a != nullptr; a = a->wrapped()) {
    if (const auto* layer = dynamic_cast<const Layer*>(a)) return layer;
  }
  return nullptr;
}

/// The reports of the layers round `agent`, innermost first (the order they stack in).
std::vector<LayerReport> layer_reports(const Agent& agent);

/// What an agent may know about the robot it drives: its limits and footprints, and
/// where its LiDAR's rays point. (Nothing about the world beyond the sensor.)
struct AgentContext {
  RobotConfig robot;
  LidarConfig lidar;
};

/// Creates an agent from its spec: "idle", "random", "straight", "dwa" or
/// "dwa:KEY=VALUE,..." (see DwaConfig). Throws std::invalid_argument naming the
/// spec if it is unknown or malformed.
std::unique_ptr<Agent> make_agent(const std::string& spec, const AgentContext& context = {});

/// Agents that ignore obstacles: references for tests and sanity checks.
class IdleAgent : public Agent {
 public:
  std::string spec() const override { return "idle"; }
  Twist act(const Observation&) override { return {}; }
  std::unique_ptr<Agent> clone() const override { return std::make_unique<IdleAgent>(*this); }
};

/// Uniform random commands within the robot's limits.
class RandomAgent : public Agent {
 public:
  explicit RandomAgent(const RobotConfig& robot) : robot_(robot) {}
  std::string spec() const override { return "random"; }
  void reset(std::uint64_t seed) override { rng_.reseed(seed); }
  Twist act(const Observation&) override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<RandomAgent>(*this); }

 private:
  RobotConfig robot_;
  Rng rng_;
};

/// Turns towards the goal and drives straight at it at full speed.
class StraightAgent : public Agent {
 public:
  explicit StraightAgent(const RobotConfig& robot) : robot_(robot) {}
  std::string spec() const override { return "straight"; }
  Twist act(const Observation& obs) override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<StraightAgent>(*this); }

 private:
  RobotConfig robot_;
};

}  // namespace hrlnav
