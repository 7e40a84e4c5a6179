#pragma once
// Running one episode of an agent in an environment, with what the evaluation
// reports about it.
#include <cstdint>
#include <functional>
#include <string>

#include "hrlnav/agents/agent.hpp"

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
};

/// Called after reset (step 0) and after every step, e.g. to record frames.
using StepObserver = std::function<void(const NavEnv& env, const StepResult* last)>;

/// Resets `env` and `agent` with `seed` and runs until the episode ends.
EpisodeResult run_episode(NavEnv& env, Agent& agent, std::uint64_t seed, const StepObserver& observer = {});

}  // namespace hrlnav
