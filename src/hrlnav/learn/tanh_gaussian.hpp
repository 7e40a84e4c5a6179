#pragma once
// The squashed (tanh) Gaussian policy distribution of SAC: a = tanh(u),
// u ~ N(mean, exp(log_std)^2), with the change-of-variables correction.
#include <torch/types.h>

namespace hrlnav::learn {

struct SquashedSample {
  torch::Tensor action;    ///< [B, A] in (-1, 1)
  torch::Tensor log_prob;  ///< [B]: log density of `action`
};

/// log p(tanh(u)) for pre-squash values u [B, A]; sums over the action dims.
/// The correction log(1 - tanh(u)^2) is computed as 2 (log 2 - u - softplus(-2u)),
/// which stays finite where tanh saturates.
torch::Tensor tanh_gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean, const torch::Tensor& log_std);

/// Reparameterised sample from given standard-normal noise [B, A] (so the caller's
/// generator decides every draw), differentiable in mean and log_std.
SquashedSample sample_tanh_gaussian(const torch::Tensor& mean, const torch::Tensor& log_std,
                                    const torch::Tensor& noise);

}  // namespace hrlnav::learn
