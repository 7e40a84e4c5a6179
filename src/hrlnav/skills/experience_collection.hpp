#pragma once
// The parallel environments of a training run as its loop steps them: the open
// episodes, the policy's inputs for their current observations, and each step's
// writes to a replay buffer (or to a log of them that a learner elsewhere replays).
// The learner and every collector process of a distributed run each own one.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <torch/types.h>
#include <nlohmann/json.hpp>

#include "hrlnav/learn/transition_sink.hpp"
#include "hrlnav/sim/vec_env.hpp"
#include "hrlnav/skills/training_loop.hpp"
#include "hrlnav/skills/training_metrics.hpp"

namespace hrlnav {

class ExperienceCollection {
 public:
  ExperienceCollection(TrainingTask& task, const NavEnv& prototype, int envs, int threads);

  int size() const noexcept { return envs_.size(); }
  /// New episodes in every environment from `seed` (the task draws its part with `rng`);
  /// their first observations go to `sink`.
  void start(std::uint64_t seed, Rng& rng, learn::TransitionSink& sink);
  /// The environments and open episodes, so that restore() continues them exactly.
  nlohmann::json to_json() const;
  /// Puts everything back where to_json() found it (InputError naming `source`).
  void restore(const nlohmann::json& saved, const std::string& source);

  /// The policy's inputs for the current observations: signal [N, L] and features
  /// [N, D], views of this object's memory (valid until the next step).
  torch::Tensor signal();
  torch::Tensor features();
  /// Steps every environment with `actions` [N, A] in [-1, 1]: transitions to `sink`,
  /// finished episodes to `stats` (the task draws the next ones with `rng`).
  void step(const torch::Tensor& actions, Rng& rng, learn::TransitionSink& sink, EpochStats& stats);

  void set_goal_distance_range(double lo, double hi) { envs_.set_goal_distance_range(lo, hi); }

 private:
  /// One environment's running episode as the trainer sees it.
  struct Track {
    double return_ = 0;
    int length = 0;
    bool crashed = false;         ///< at any step (where a crash does not end the episode)
    std::vector<Twist> commands;  ///< what the episode has done so far: replayed on an exact resume
  };
  std::span<float> signal_of(std::size_t i);
  std::span<float> features_of(std::size_t i);
  std::span<float> achieved_of(std::size_t i);
  learn::ObservationView view(std::size_t i);
  void encode(std::size_t i, const Observation& o, const Pose2& pose);

  TrainingTask& task_;
  int rays_, features_n_, achieved_n_, actions_n_;
  VecEnv envs_;
  std::vector<Track> tracks_;
  std::vector<float> signal_, features_, achieved_;
};

}  // namespace hrlnav
