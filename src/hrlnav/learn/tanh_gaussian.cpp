#include "hrlnav/learn/tanh_gaussian.hpp"

#include <cmath>
#include <numbers>

#include <torch/torch.h>

namespace hrlnav::learn {

torch::Tensor tanh_gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean, const torch::Tensor& log_std) {
  const double half_log_two_pi = 0.5 * std::log(2.0 * std::numbers::pi);
  const torch::Tensor z = (u - mean) * torch::exp(-log_std);
  const torch::Tensor gaussian = -0.5 * z * z - log_std - half_log_two_pi;
  const torch::Tensor log_det = 2.0 * (std::numbers::ln2 - u - torch::nn::functional::softplus(-2.0 * u));
  return (gaussian - log_det).sum(-1);
}

SquashedSample sample_tanh_gaussian(const torch::Tensor& mean, const torch::Tensor& log_std,
                                    const torch::Tensor& noise) {
  const torch::Tensor u = mean + torch::exp(log_std) * noise;
  return {torch::tanh(u), tanh_gaussian_log_prob(u, mean, log_std)};
}

}  // namespace hrlnav::learn
