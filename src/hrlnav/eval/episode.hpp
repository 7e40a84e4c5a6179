#pragma once
// Running one episode of an agent in an environment, with what the evaluation
// reports about it.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hrlnav/agents/agent.hpp"
#include "hrlnav/planning/route_guide.hpp"

namespace hrlnav {

enum class Outcome { kSuccess, kCollision, kTimeout };
const char* to_string(Outcome o) noexcept;

struct EpisodeResult {
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::kTimeout;
  int steps = 0;
  double time_s = 0.0;
  double path_length_m = 0.0;
  int collisions = 0;  ///< crash steps (more than one only when crashes do not end episodes)
  /// The deployment layers it ran behind (the route guide first, then the agent's
  /// layers innermost first), with their counters for this episode.
  std::vector<LayerReport> layers;

  /// A layer counter's value this episode (e.g. "shield_interventions"), 0 without that layer.
  int count(const std::string& counter) const {
    int n = 0;
    for (const LayerReport& l : layers) n += l.count(counter);
    return n;
  }
};

/// Called after reset (step 0) and after every step, e.g. to record frames.
using StepObserver = std::function<void(const NavEnv& env, const StepResult* last)>;

/// Resets `env` and `agent` with `seed` and runs until the episode ends. With a
/// `route`, the agent sees the carrot of a RouteGuide on the world's map as
/// its goal (the episode still ends at the real goal).
EpisodeResult run_episode(NavEnv& env, Agent& agent, std::uint64_t seed, const StepObserver& observer = {},
                          const std::optional<RouteGuideConfig>& route = std::nullopt);

}  // namespace hrlnav
