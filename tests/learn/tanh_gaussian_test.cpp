#include "hrlnav/learn/tanh_gaussian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <torch/torch.h>

namespace hrlnav::learn {
namespace {

// The density of a = tanh(u), u ~ N(m, s^2), written out directly in double:
// log N(u; m, s) - sum log(1 - tanh(u)^2).
double direct_log_prob(const std::vector<double>& u, const std::vector<double>& m, const std::vector<double>& log_s) {
  double total = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double s = std::exp(log_s[i]);
    const double z = (u[i] - m[i]) / s;
    total += -0.5 * z * z - std::log(s) - 0.5 * std::log(2 * std::numbers::pi);
    total -= std::log(1.0 - std::tanh(u[i]) * std::tanh(u[i]));
  }
  return total;
}

TEST(TanhGaussian, LogProbMatchesTheDirectFormula) {
  const std::vector<std::vector<double>> cases = {{0.3, -1.2}, {0.0, 0.0}, {2.5, -0.7}, {-3.0, 1.9}};
  const std::vector<double> mean = {0.1, -0.5}, log_std = {-0.3, 0.4};
  for (const auto& u : cases) {
    const auto t = [](const std::vector<double>& v) { return torch::tensor(v, torch::kDouble).unsqueeze(0); };
    const double got = tanh_gaussian_log_prob(t(u), t(mean), t(log_std)).item<double>();
    EXPECT_NEAR(got, direct_log_prob(u, mean, log_std), 1e-9) << "u = " << u[0] << ", " << u[1];
  }
}

TEST(TanhGaussian, StaysFiniteWhereTanhSaturates) {
  // 1 - tanh(u)^2 underflows to 0 in float for |u| > ~9: the stable form must not.
  const torch::Tensor u = torch::tensor({{20.0F, -30.0F}});
  const torch::Tensor lp = tanh_gaussian_log_prob(u, torch::zeros({1, 2}), torch::zeros({1, 2}));
  EXPECT_TRUE(std::isfinite(lp.item<float>()));
  // Analytically: -(u^2)/2 - log sqrt(2 pi) - log(4) + 2|u| per dim (asymptotically exact).
  const double expected =
      (-200.0 - 450.0) - std::log(2 * std::numbers::pi) + 2 * (20.0 + 30.0) - 2 * 2 * std::numbers::ln2;
  EXPECT_NEAR(lp.item<float>(), expected, 1e-2);
}

TEST(TanhGaussian, SampleIsTanhOfTheShiftedNoiseAndDifferentiable) {
  const torch::Tensor mean = torch::tensor({{0.2F, -0.4F}}, torch::requires_grad());
  const torch::Tensor log_std = torch::tensor({{-1.0F, 0.5F}}, torch::requires_grad());
  const torch::Tensor noise = torch::tensor({{1.5F, -0.3F}});
  const SquashedSample s = sample_tanh_gaussian(mean, log_std, noise);
  const torch::Tensor expected = torch::tanh(mean + torch::exp(log_std) * noise);
  EXPECT_TRUE(torch::allclose(s.action, expected));
  EXPECT_LT(s.action.abs().max().item<float>(), 1.0F);
  s.log_prob.sum().backward();
  ASSERT_TRUE(mean.grad().defined());
  EXPECT_GT(mean.grad().abs().sum().item<float>(), 0.0F);
  EXPECT_GT(log_std.grad().abs().sum().item<float>(), 0.0F);
}

TEST(TanhGaussian, IntegratesToOneOverTheSquashedInterval) {
  // 1-D density of a = tanh(u) on (-1, 1), integrated numerically in a.
  const double m = 0.3, log_s = -0.2;
  const int n = 200000;
  const torch::Tensor a = -1.0 + (torch::arange(n, torch::kDouble) + 0.5) * (2.0 / n);
  const torch::Tensor u = torch::atanh(a).unsqueeze(1);
  const torch::Tensor lp =
      tanh_gaussian_log_prob(u, torch::full({n, 1}, m, torch::kDouble), torch::full({n, 1}, log_s, torch::kDouble));
  const double integral = (torch::exp(lp) * (2.0 / n)).sum().item<double>();
  EXPECT_NEAR(integral, 1.0, 1e-3);
}

}  // namespace
}  // namespace hrlnav::learn
