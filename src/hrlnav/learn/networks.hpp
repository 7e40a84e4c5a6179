#pragma once
// The Long et al. (2018) network of PAPER.md §4, generic over what the inputs
// mean: a 1-D signal (a LiDAR scan, or several stacked as channels) goes through two strided convolutions and a
// dense layer; a flat feature vector joins after the encoder.
//
// Ensembles (the twin critics) are K members in one module, evaluated together.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <torch/nn/module.h>
#include <torch/types.h>

#include "hrlnav/core/random.hpp"

namespace hrlnav::learn {

struct ObservationShape {
  int signal_length = 512;  ///< e.g. LiDAR rays, per channel
  int feature_dim = 9;      ///< e.g. goal polar (2) + velocity (2) + skill (5)
  /// Signals side by side, e.g. consecutive scans (LONG stacks 3). A signal tensor is
  /// [B, signal_channels * signal_length], channel after channel.
  int signal_channels = 1;
};

struct NetworkShape {
  int channels = 32;         ///< per convolution (Long et al.: 32)
  int encoder_hidden = 256;  ///< dense layer after the convolutions
  int hidden = 128;          ///< dense layer after the features join
};

/// Arithmetic of the encoder (convolutions and dense layer), the bulk of the
/// network's cost. bfloat16: the products take bfloat16 inputs (float32 weights,
/// outputs and everything after the encoder stay float32; gradients reach the
/// float32 weights), which oneDNN runs on AVX512-BF16 / AMX units several times
/// faster than float32 GEMM. An extension; the paper trains in float32.
enum class Precision { float32, bfloat16 };

/// bfloat16 where the CPU has AVX512-BF16 (checked at run time), float32 elsewhere:
/// the default, since learning reaches the same success in both (tests/skills/learning_test).
Precision native_precision();

/// "float32" / "bfloat16" / "auto" (native_precision()); parse_precision throws
/// std::invalid_argument on other text.
std::string to_string(Precision p);
Precision parse_precision(const std::string& text);

/// Length of the flattened convolution output for a signal length (4096 for 512).
int encoder_output_size(int signal_length, int channels);

/// Parameters an EnsembleNet of these dimensions holds, in 64 bits, so that a file's
/// declared dimensions can be checked against its size before anything is allocated.
std::int64_t parameter_count(int members, ObservationShape obs, int extra_dim, int out_dim, NetworkShape shape,
                             bool shared_encoder = false);

/// K encoders + K MLP heads (or one encoder that the K heads share). forward() gives [K, B, out].
class EnsembleNetImpl : public torch::nn::Module {
 public:
  /// `extra_dim`: inputs joined after the encoder; `out_dim`: outputs per member.
  /// `shared_encoder`: one encoder for all members (its parameters are member 0's).
  EnsembleNetImpl(int members, ObservationShape obs, int extra_dim, int out_dim, NetworkShape shape,
                  bool shared_encoder = false);

  /// signal [B, channels * L] -> [K, B, encoder_hidden].
  torch::Tensor encode(const torch::Tensor& signal) const;
  /// encoded [K, B, H], extra [B, E] -> [K, B, out]. With `frozen`, the head's
  /// parameters are detached: gradients flow only into `extra` (SAC's policy loss
  /// must not train the critic).
  torch::Tensor head(const torch::Tensor& encoded, const torch::Tensor& extra, bool frozen = false) const;
  torch::Tensor forward(const torch::Tensor& signal, const torch::Tensor& extra) const {
    return head(encode(signal), extra);
  }

  /// Re-initialises every parameter from `rng` (PyTorch's default fan-in uniform;
  /// output layer U(-3e-3, 3e-3) as in the SAC reference), independent of torch's RNG.
  void initialise(Rng& rng);

  void set_encoder_precision(Precision p) noexcept { precision_ = p; }
  /// For a network that no longer learns (a deployed policy): stores the encoder's
  /// weights in bfloat16 and runs it in bfloat16, so that a call reads half the bytes
  /// and casts nothing. The weights cannot go back to float32.
  void freeze_encoder_in_bfloat16();
  Precision encoder_precision() const noexcept { return precision_; }

  /// Copies member `member`'s encoder of `source` (same observation and shape) into every
  /// encoder of this network, without gradients.
  void copy_encoder_from(const EnsembleNetImpl& source, int member = 0);
  /// The parameters after the encoders (the MLP heads).
  std::vector<torch::Tensor> head_parameters() const;

  int members() const noexcept { return members_; }
  ObservationShape observation() const noexcept { return obs_; }
  NetworkShape shape() const noexcept { return shape_; }

 private:
  int members_;
  bool shared_encoder_;
  ObservationShape obs_;
  NetworkShape shape_;
  Precision precision_ = Precision::float32;
  struct Member {
    // Encoder (undefined for members after the first with a shared encoder).
    torch::Tensor conv1_w, conv1_b;  // [C, signal channels, 5]
    torch::Tensor conv2_w, conv2_b;  // [C, C, 3]
    torch::Tensor enc_w, enc_b;      // [flat, H]
    torch::Tensor hid_w, hid_b;      // [H + E, hidden]
    torch::Tensor out_w, out_b;      // [hidden, out]
  };
  std::vector<Member> members_params_;
};
TORCH_MODULE(EnsembleNet);

/// Copies `source`'s parameters into `target` (same architecture).
void copy_parameters(torch::nn::Module& target, const torch::nn::Module& source);
/// The parameters' bytes, in order: weights sent to another process.
std::vector<std::uint8_t> parameter_bytes(const torch::nn::Module& module);
/// Sets the parameters from parameter_bytes() of a module of the same architecture;
/// std::invalid_argument if the size differs.
void load_parameter_bytes(torch::nn::Module& module, std::span<const std::uint8_t> bytes);
/// FNV-1a over the parameters' float bytes, as 16 hex digits: identifies weights.
std::string fingerprint(const torch::nn::Module& module);
/// target <- (1 - tau) target + tau source, without gradients (Polyak averaging).
void polyak_update(torch::nn::Module& target, const torch::nn::Module& source, double tau);

}  // namespace hrlnav::learn
