#pragma once
// N environments stepped in parallel (OpenMP threads). Each environment owns its
// generator and its episodes' seeds derive from (base seed, env index, episode
// number), so results are bit-identical for any thread count.
#include <cstdint>
#include <span>
#include <vector>

#include "hrlnav/sim/nav_env.hpp"

namespace hrlnav {

class VecEnv {
 public:
  /// `count` copies of `prototype`; `threads` workers (>= 1).
  VecEnv(const NavEnv& prototype, int count, int threads);

  int size() const noexcept { return static_cast<int>(envs_.size()); }
  int threads() const noexcept { return threads_; }
  void set_threads(int threads);

  /// Resets every environment: env i's k-th episode uses derive_seed(seed, i, k).
  std::vector<Observation> reset(std::uint64_t seed);
  /// Steps env i with actions[i]. With auto_reset, an environment whose episode
  /// ended starts its next episode at once: its result keeps the final step's
  /// terms and flags, while `observation` becomes the new episode's first one and
  /// the last observation of the old episode moves to final_observations()[i].
  std::vector<StepResult> step(std::span<const Twist> actions);

  bool auto_reset = true;
  const std::vector<Observation>& final_observations() const noexcept { return final_observations_; }
  NavEnv& env(int i) { return envs_.at(static_cast<std::size_t>(i)); }
  const NavEnv& env(int i) const { return envs_.at(static_cast<std::size_t>(i)); }
  std::uint64_t episodes_started(int i) const { return episode_.at(static_cast<std::size_t>(i)); }

 private:
  std::vector<NavEnv> envs_;
  std::vector<std::uint64_t> episode_;
  std::vector<Observation> final_observations_;
  std::uint64_t seed_ = 0;
  int threads_ = 1;
};

}  // namespace hrlnav
