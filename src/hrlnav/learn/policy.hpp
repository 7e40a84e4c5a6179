#pragma once
// A trained actor for deployment: loads the actor of a SAC checkpoint or policy
// file and gives deterministic actions (tanh of the mean), without gradients.
#include <filesystem>
#include <string>

#include <torch/types.h>
#include <nlohmann/json.hpp>

#include "hrlnav/learn/networks.hpp"

namespace hrlnav::learn {

/// The header of a file holding a squashed-Gaussian actor of these dimensions (SAC's
/// checkpoints and policy files, PPO's policy files), which Policy::load checks.
nlohmann::json actor_header(ObservationShape obs, int action_dim, NetworkShape shape, double log_std_min,
                            double log_std_max);

class Policy {
 public:
  /// Throws InputError naming the file and field for a missing, corrupt or
  /// mismatched file. With `encoder` bfloat16 the encoder runs on bfloat16 weights
  /// (EnsembleNetImpl::freeze_encoder_in_bfloat16): for many small calls where
  /// float32's exact actions do not matter (the learned crowd's people).
  static Policy load(const std::filesystem::path& path, torch::Device device = torch::kCPU,
                     Precision encoder = Precision::float32);

  /// Deterministic actions in [-1, 1]^A (signal [B, L], features [B, D]), on the CPU.
  torch::Tensor act(const torch::Tensor& signal, const torch::Tensor& features) const;

  /// The caller's information saved with the weights (e.g. normalisation, names).
  const nlohmann::json& info() const noexcept { return info_; }
  ObservationShape observation() const noexcept { return actor_->observation(); }
  int action_dim() const noexcept { return action_dim_; }
  const std::string& source() const noexcept { return source_; }
  /// A fingerprint of the weights as saved (FNV-1a over the parameters' float32 bytes), so
  /// that a policy trained on top of this one can check it gets the same weights.
  const std::string& fingerprint() const noexcept { return fingerprint_; }

 private:
  Policy(EnsembleNet actor, int action_dim, double log_std_min, double log_std_max, nlohmann::json info,
         std::string source, torch::Device device);
  EnsembleNet actor_;
  int action_dim_;
  double log_std_min_, log_std_max_;
  nlohmann::json info_;
  std::string source_;
  torch::Device device_;
  std::string fingerprint_;
};

}  // namespace hrlnav::learn
