#include "hrlnav/learn/ppo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "hrlnav/core/error.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/learn/sac.hpp"

namespace hrlnav::learn {
namespace {

namespace fs = std::filesystem;

PpoConfig small_config() {
  PpoConfig c;
  c.network = {4, 16, 16};
  c.encoder_precision = Precision::float32;
  return c;
}

TEST(Ppo, AdvantagesEqualTheDiscountedSumOfTdErrorsWithinEachEpisode) {
  const int T = 7, N = 3;
  const double gamma = 0.9, lambda = 0.8;
  Rng rng(5);
  torch::Tensor rewards = torch::empty({T, N}), values = torch::empty({T, N}), next_values = torch::empty({T, N});
  for (int t = 0; t < T; ++t) {
    for (int i = 0; i < N; ++i) {
      rewards[t][i] = rng.uniform(-1.0, 1.0);
      values[t][i] = rng.uniform(-1.0, 1.0);
      next_values[t][i] = rng.uniform(-1.0, 1.0);
    }
  }
  torch::Tensor terminal = torch::zeros({T, N}), end = torch::zeros({T, N});
  terminal[2][0] = 1;  // env 0: an episode ends at a crash after step 2
  end[2][0] = 1;
  end[4][1] = 1;  // env 1: the time limit after step 4 (bootstrapped from its final observation)
  const auto [advantages, returns] = generalised_advantages(rewards, values, next_values, terminal, end, gamma, lambda);
  for (int i = 0; i < N; ++i) {
    for (int t = 0; t < T; ++t) {
      double expected = 0.0, weight = 1.0;
      for (int k = t; k < T; ++k) {
        const double delta = rewards[k][i].item<double>() +
                             gamma * (1.0 - terminal[k][i].item<double>()) * next_values[k][i].item<double>() -
                             values[k][i].item<double>();
        expected += weight * delta;
        if (end[k][i].item<double>() > 0.5) break;
        weight *= gamma * lambda;
      }
      EXPECT_NEAR(advantages[t][i].item<double>(), expected, 1e-5) << "t " << t << " env " << i;
      EXPECT_NEAR(returns[t][i].item<double>(), expected + values[t][i].item<double>(), 1e-5);
    }
  }
}

TEST(Ppo, TheClippedObjectiveStopsPushingOnceTheRatioLeavesTheRangeInTheAdvantagesDirection) {
  const double clip = 0.2;
  // Ratios 1.5 and 1.1 with a positive advantage, 0.5 and 1.5 with a negative one.
  const torch::Tensor ratio = torch::tensor({1.5, 1.1, 0.5, 1.5}, torch::kDouble);
  const torch::Tensor advantages = torch::tensor({1.0, 1.0, -1.0, -1.0}, torch::kDouble);
  const torch::Tensor old_log_prob = torch::zeros({4}, torch::kDouble);
  torch::Tensor log_prob = ratio.log().clone().set_requires_grad(true);
  clipped_surrogate_loss(log_prob, old_log_prob, advantages, clip).backward();
  const torch::Tensor g = log_prob.grad();
  // d/dlogp of -mean(r A) is -r A / n where the unclipped term is the smaller one.
  EXPECT_DOUBLE_EQ(g[0].item<double>(), 0.0);               // r > 1 + eps, A > 0: clipped
  EXPECT_NEAR(g[1].item<double>(), -1.1 * 1.0 / 4, 1e-12);  // inside the range
  EXPECT_DOUBLE_EQ(g[2].item<double>(), 0.0);               // r < 1 - eps, A < 0: clipped
  EXPECT_NEAR(g[3].item<double>(), 1.5 * 1.0 / 4, 1e-12);   // r > 1 + eps, A < 0: still pulled back
}

TEST(Ppo, LearnsAContextualBandit) {
  // One-step episodes: a feature x in [-1, 1], the best action 0.6 x, reward -(a - 0.6 x)^2.
  PpoConfig c = small_config();
  // At 3e-3 the converged policy random-walks away again (Adam scales the normalised
  // advantages' noise to full-size steps): -0.001 after 20 updates, -0.2 after 60 on an
  // AVX2 EPYC, where another CPU's rounding happened to stay near the optimum.
  c.policy_lr = 1e-3;
  c.value_lr = 3e-3;
  c.policy_epochs = 4;
  c.value_epochs = 4;
  c.minibatch_size = 128;
  Ppo ppo({8, 1}, 1, c, 3);
  Rng rng(4);
  const int rows = 512;
  const auto batch_reward = [&](bool deterministic, Rollout* out) {
    torch::Tensor signal = torch::zeros({rows, 8}), features = torch::empty({rows, 1});
    for (int r = 0; r < rows; ++r) features[r][0] = rng.uniform(-1.0, 1.0);
    const Ppo::Step s = ppo.act(signal, features, deterministic, rng);
    const torch::Tensor reward = -(s.action.squeeze(1) - 0.6 * features.squeeze(1)).pow(2);
    if (out != nullptr) *out = {signal, features, s.pre_tanh, s.log_prob, reward - s.value, reward};
    return reward.mean().item<double>();
  };
  const double before = batch_reward(true, nullptr);
  for (int k = 0; k < 60; ++k) {
    Rollout r;
    batch_reward(false, &r);
    const PpoMetrics m = ppo.update(r, rng);
    ASSERT_TRUE(std::isfinite(m.policy_loss) && std::isfinite(m.value_loss));
  }
  const double after = batch_reward(true, nullptr);
  EXPECT_GT(after, -0.01) << "before " << before;
  EXPECT_GT(after, before + 0.02);
  EXPECT_EQ(ppo.updates(), 60);
}

class PpoFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hrlnav_ppo_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PpoFiles, ACheckpointResumesExactlyAndThePolicyFileDeploys) {
  Ppo a({16, 3}, 2, small_config(), 1);
  const torch::Tensor signal = torch::rand({5, 16}), features = torch::rand({5, 3});
  Rng rng(2);
  a.save(dir_ / "ckpt.pt", {{"epoch", 7}});
  Ppo b({16, 3}, 2, small_config(), 99);
  EXPECT_EQ(b.load(dir_ / "ckpt.pt").at("epoch"), 7);
  EXPECT_TRUE(torch::equal(a.act(signal, features, true, rng).action, b.act(signal, features, true, rng).action));
  EXPECT_TRUE(torch::equal(a.value(signal, features), b.value(signal, features)));
  a.save_policy(dir_ / "policy.pt", {{"algorithm", "ppo"}});
  const Policy policy = Policy::load(dir_ / "policy.pt");
  EXPECT_TRUE(torch::allclose(policy.act(signal, features), a.act(signal, features, true, rng).action));
  EXPECT_EQ(policy.info().at("algorithm"), "ppo");
}

TEST_F(PpoFiles, WrongFilesAndSettingsAreRefusedByName) {
  SacConfig sac_config;
  sac_config.network = {4, 16, 16};
  Sac({16, 3}, 2, sac_config, 1).save(dir_ / "sac.pt", {});
  Ppo ppo({16, 3}, 2, small_config(), 1);
  try {
    ppo.load(dir_ / "sac.pt");
    ADD_FAILURE() << "a SAC checkpoint was taken for PPO's";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "format");
  }
  Ppo(/*obs*/ {16, 4}, 2, small_config(), 1).save(dir_ / "other.pt", {});
  try {
    ppo.load(dir_ / "other.pt");
    ADD_FAILURE() << "another architecture was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "feature_dim");
  }
  PpoConfig bad = small_config();
  bad.clip = 1.5;
  try {
    Ppo({16, 3}, 2, bad, 1);
    ADD_FAILURE() << "clip 1.5 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clip"), std::string::npos);
  }
}

}  // namespace
}  // namespace hrlnav::learn
