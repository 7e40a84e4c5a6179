#pragma once
// Soft Actor-Critic (Haarnoja et al. 2018) with automatic entropy tuning, twin
// critics with Polyak-averaged targets and Adam, on the Long et al. network.
// Navigation-agnostic: observations are a signal plus a feature vector.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>

#include <torch/optim/adam.h>
#include <torch/serialize/archive.h>
#include <torch/types.h>
#include <nlohmann/json.hpp>

#include "hrlnav/core/random.hpp"
#include "hrlnav/learn/networks.hpp"
#include "hrlnav/learn/replay_buffer.hpp"

namespace hrlnav::learn {

/// Defaults are the paper's phase-1 values (PAPER.md §4).
struct SacConfig {
  double actor_lr = 1e-4;
  double critic_lr = 1e-4;
  double alpha_lr = 1e-4;
  double tau = 5e-4;    ///< target smoothing
  double gamma = 0.99;  ///< discount
  /// Rewards summed over up to this many steps per target (the sampler builds them;
  /// 1: the reference's one-step targets).
  int n_step = 1;
  int batch_size = 256;
  double initial_alpha = 1.0;
  bool auto_entropy = true;
  std::optional<double> target_entropy;  ///< default: -action_dim
  double log_std_min = -20.0;
  double log_std_max = 2.0;
  NetworkShape network;
  Precision encoder_precision = native_precision();  ///< of all networks in updates and actions
  /// One encoder for both critics (and one for both targets), which the actor reads
  /// detached, as in SAC-AE and DrQ: an update runs 3 encoder passes and 1 backward
  /// instead of 6 and 3. The actor's own encoder is kept a copy of the critics', so
  /// its files deploy as before. false: the paper's separate networks.
  bool shared_encoder = false;
  /// Fine-tuning: after load_actor(), the policy loss adds this times mean |Q| times
  /// the squared distance between the actor's mean action and the loaded actor's
  /// (a frozen copy, the anchor), so that fresh critics cannot drag the actor far
  /// from what it knew (as TD3+BC anchors to data actions). 0: no anchor.
  double anchor_weight = 0.0;
  /// With > 0, the anchor's weight falls linearly from anchor_weight to 0 over this
  /// many actor updates, so that the actor is held while the critics are still wrong
  /// and free once they have learnt the new worlds. 0: the weight stays.
  std::int64_t anchor_decay_updates = 0;
};

struct UpdateMetrics {
  double critic_loss = 0;
  double actor_loss = 0;
  double alpha_loss = 0;
  double anchor_loss = 0;  ///< the anchor's share of the actor loss
  double alpha = 0;
  double q_mean = 0;
  double log_prob_mean = 0;
  /// The actor's pre-tanh means on the batch: their mean magnitude, and the share of
  /// action components whose tanh lies within 1 % of a bound (|tanh| > 0.98). Where
  /// the critic's slope never turns, means run off and the policy pins to a bound.
  double pre_tanh_abs_mean = 0;
  double saturated_share = 0;
};

class Sac {
 public:
  Sac(ObservationShape obs, int action_dim, SacConfig config, std::uint64_t seed, torch::Device device = torch::kCPU);

  /// Actions in [-1, 1]^A for a batch (signal [B, L], features [B, D]; any device),
  /// returned on the CPU. Stochastic draws use `rng`; deterministic is tanh(mean).
  torch::Tensor act(const torch::Tensor& signal, const torch::Tensor& features, bool deterministic, Rng& rng) const;

  /// One gradient step on a batch. With `train_actor` false only the critics (and
  /// their targets) learn; the actor and the entropy coefficient are held, e.g.
  /// while fresh critics catch up with an actor from load_actor().
  UpdateMetrics update(const TransitionBatch& batch, Rng& rng, bool train_actor = true);

  /// Full training state: networks, targets, optimisers, entropy coefficient,
  /// update count, plus the caller's `state` (e.g. counters, RNG). Atomic.
  void save(const std::filesystem::path& path, const nlohmann::json& state) const;
  /// Restores what save() wrote and returns the caller's state. A file for
  /// another architecture, or a corrupt one, is an InputError naming file and field.
  nlohmann::json load(const std::filesystem::path& path);
  /// Starts the actor from the weights of a policy or training file of the same
  /// architecture (fine-tuning) and returns the policy info saved with them; with
  /// an anchor_weight they also become the anchor (saved in checkpoints).
  /// Critics, targets, optimisers and the entropy coefficient are untouched.
  nlohmann::json load_actor(const std::filesystem::path& path);
  /// The actor alone (a few MB), for deployment with Policy; `info` travels with it.
  void save_policy(const std::filesystem::path& path, const nlohmann::json& info) const;

  std::int64_t updates() const noexcept { return updates_; }
  /// Updates that trained the actor (the rest trained the critics alone).
  std::int64_t actor_updates() const noexcept { return actor_updates_; }
  /// The anchor's weight for the next actor update (anchor_weight, decayed).
  double current_anchor_weight() const noexcept;
  double alpha() const;
  const SacConfig& config() const noexcept { return config_; }
  ObservationShape observation() const noexcept { return obs_; }
  int action_dim() const noexcept { return action_dim_; }
  torch::Device device() const noexcept { return device_; }
  EnsembleNet& actor() noexcept { return actor_; }
  EnsembleNet& critic() noexcept { return critic_; }
  EnsembleNet& target_critic() noexcept { return target_critic_; }
  /// The actor's header (architecture), written into policy files and checkpoints.
  nlohmann::json header() const;
  /// header() and how the critics are built, written into checkpoints, checked on load.
  nlohmann::json checkpoint_header() const;

 private:
  torch::Tensor noise(std::int64_t rows, Rng& rng) const;
  /// A fresh, frozen network of the actor's shape for anchor_.
  void make_anchor();
  /// Opens `path` and checks that its header describes this architecture; returns the header.
  nlohmann::json open_same_architecture(torch::serialize::InputArchive& archive, const std::filesystem::path& path,
                                        const nlohmann::json& expected) const;
  /// With a shared encoder: the actor's encoder <- the critics' (after every update).
  void sync_actor_encoder();

  ObservationShape obs_;
  int action_dim_;
  SacConfig config_;
  double target_entropy_;
  torch::Device device_;
  EnsembleNet actor_;
  EnsembleNet critic_;
  EnsembleNet target_critic_;
  EnsembleNet anchor_{nullptr};  ///< the loaded actor, frozen; empty unless fine-tuning with an anchor
  torch::Tensor log_alpha_;
  std::unique_ptr<torch::optim::Adam> actor_optim_, critic_optim_, alpha_optim_;
  std::int64_t updates_ = 0;
  std::int64_t actor_updates_ = 0;
};

/// Splits actor output [B, 2A] into mean and clamped log-std.
std::pair<torch::Tensor, torch::Tensor> split_actor_output(const torch::Tensor& out, int action_dim, double log_std_min,
                                                           double log_std_max);

}  // namespace hrlnav::learn
