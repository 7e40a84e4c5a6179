#include "hrlnav/learn/networks.hpp"

#include <gtest/gtest.h>

#include <torch/torch.h>

#include "hrlnav/learn/sac.hpp"

namespace hrlnav::learn {
namespace {

constexpr ObservationShape kObs{64, 3};
constexpr NetworkShape kShape{4, 16, 8};

TEST(Networks, EncoderSizeFollowsTheConvolutionArithmetic) {
  EXPECT_EQ(encoder_output_size(512, 32), 4096);  // the paper's 512 rays -> 255 -> 128 positions
  EXPECT_EQ(encoder_output_size(64, 4), 4 * 16);
  EXPECT_THROW(encoder_output_size(1, 32), std::invalid_argument);
}

TEST(Networks, PolyakUpdateAveragesWithTau) {
  EnsembleNet source(2, kObs, 3, 1, kShape), target(2, kObs, 3, 1, kShape);
  Rng a(1), b(2);
  source->initialise(a);
  target->initialise(b);
  std::vector<torch::Tensor> before;
  for (const auto& p : target->parameters()) before.push_back(p.detach().clone());
  polyak_update(*target, *source, 0.25);
  const auto src = source->parameters(), dst = target->parameters();
  for (std::size_t i = 0; i < dst.size(); ++i) {
    EXPECT_TRUE(torch::allclose(dst[i], 0.75 * before[i] + 0.25 * src[i], 1e-6, 1e-7)) << i;
  }
  polyak_update(*target, *source, 1.0);
  EXPECT_EQ(fingerprint(*target), fingerprint(*source));
}

TEST(Networks, EnsembleMembersAreIndependentNetworks) {
  // Changing member 1's parameters must not change member 0's output.
  EnsembleNet net(2, kObs, 3, 1, kShape);
  const torch::Tensor signal = torch::rand({5, kObs.signal_length}), extra = torch::rand({5, 3});
  const torch::Tensor before = net->forward(signal, extra);
  ASSERT_EQ(before.sizes(), (std::vector<std::int64_t>{2, 5, 1}));
  {
    torch::NoGradGuard no_grad;
    for (auto& item : net->named_parameters()) {
      if (item.key().rfind("m1_", 0) == 0) item.value().add_(0.5);
    }
  }
  const torch::Tensor after = net->forward(signal, extra);
  EXPECT_TRUE(torch::equal(before[0], after[0]));
  EXPECT_FALSE(torch::equal(before[1], after[1]));
}

TEST(Networks, StackedSignalsAreChannelsOfTheFirstConvolution) {
  const ObservationShape stacked{64, 3, 3};
  EnsembleNet net(1, stacked, 3, 2, kShape);
  std::int64_t weights = 0;
  for (const auto& p : net->parameters()) weights += p.numel();
  EXPECT_EQ(weights, parameter_count(1, stacked, 3, 2, kShape));
  EXPECT_EQ(weights - parameter_count(1, kObs, 3, 2, kShape), 2 * 4 * 5);  // two more input channels of conv1
  const torch::Tensor signal = torch::rand({5, 3 * 64}), extra = torch::rand({5, 3});
  const torch::Tensor before = net->forward(signal, extra);
  ASSERT_EQ(before.sizes(), (std::vector<std::int64_t>{1, 5, 2}));
  // The oldest channel (the first 64 values) is an input: changing it changes the output.
  torch::Tensor older = signal.clone();
  older.narrow(1, 0, 64).add_(0.5);
  EXPECT_FALSE(torch::allclose(net->forward(older, extra), before));
  EXPECT_THROW(EnsembleNet(1, ObservationShape{64, 3, 0}, 3, 2, kShape), std::invalid_argument);
}

TEST(Networks, Bfloat16EncoderFollowsFloat32AndTrainsFloat32Weights) {
  // The paper network's encoder at both precisions, same weights: outputs and
  // gradients agree to within a few per cent (bfloat16 keeps ~3 significant digits,
  // and the rounding adds up through the layers; a broken path is off by ~100 %).
  EnsembleNet net(1, ObservationShape{512, 3}, 3, 2, NetworkShape{});
  torch::manual_seed(7);
  const torch::Tensor signal = torch::rand({8, 512}), extra = torch::rand({8, 3});
  std::vector<torch::Tensor> outputs, grads;
  for (Precision p : {Precision::float32, Precision::bfloat16}) {
    net->set_encoder_precision(p);
    net->zero_grad();
    const torch::Tensor out = net->forward(signal, extra);
    EXPECT_EQ(out.scalar_type(), torch::kFloat);
    out.square().sum().backward();
    outputs.push_back(out.detach());
    grads.push_back(net->named_parameters()["m0_enc_w"].grad().clone());
  }
  EXPECT_EQ(grads[1].scalar_type(), torch::kFloat);
  EXPECT_FALSE(torch::equal(outputs[0], outputs[1]));  // it did run in bfloat16
  EXPECT_TRUE(torch::allclose(outputs[1], outputs[0], 2e-2, 2e-3));
  const double grad_error = (grads[1] - grads[0]).norm().item<double>() / grads[0].norm().item<double>();
  // Native kernels (AVX512-BF16, AMX) accumulate in float32; LibTorch's emulation on other
  // CPUs rounds more often (8 % measured on an AVX2 EPYC).
  EXPECT_LT(grad_error, native_precision() == Precision::bfloat16 ? 5e-2 : 1.5e-1);
  EXPECT_EQ(parse_precision(to_string(Precision::bfloat16)), Precision::bfloat16);
  EXPECT_THROW(parse_precision("float16"), std::invalid_argument);
}

TEST(Networks, TheDefaultPrecisionIsBfloat16ExactlyWhereTheCpuHasIt) {
  const Precision expected = __builtin_cpu_supports("avx512bf16") ? Precision::bfloat16 : Precision::float32;
  EXPECT_EQ(native_precision(), expected);
  EXPECT_EQ(parse_precision("auto"), expected);
  EXPECT_EQ(SacConfig{}.encoder_precision, expected);
}

TEST(Networks, FrozenHeadPassesGradientsOnlyToItsInput) {
  EnsembleNet net(2, kObs, 3, 1, kShape);
  const torch::Tensor signal = torch::rand({4, kObs.signal_length});
  const torch::Tensor extra = torch::rand({4, 3}, torch::requires_grad());
  net->head(net->encode(signal).detach(), extra, true).sum().backward();
  for (const auto& p : net->parameters()) EXPECT_FALSE(p.grad().defined());
  ASSERT_TRUE(extra.grad().defined());
  EXPECT_GT(extra.grad().abs().sum().item<float>(), 0.0F);
}

TEST(Networks, InitialisationComesFromTheCallersGenerator) {
  EnsembleNet a(1, kObs, 3, 2, kShape), b(1, kObs, 3, 2, kShape);
  Rng r1(7), r2(7), r3(8);
  a->initialise(r1);
  b->initialise(r2);
  EXPECT_EQ(fingerprint(*a), fingerprint(*b));
  b->initialise(r3);
  EXPECT_NE(fingerprint(*a), fingerprint(*b));
}

}  // namespace
}  // namespace hrlnav::learn
