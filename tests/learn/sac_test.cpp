#include "hrlnav/learn/sac.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "hrlnav/learn/policy.hpp"
#include "support/expect_input_error.hpp"

namespace hrlnav::learn {
namespace {

constexpr ObservationShape kObs{32, 3};

SacConfig small_config() {
  SacConfig c;
  c.network = {4, 16, 16};
  c.batch_size = 32;
  c.actor_lr = c.critic_lr = c.alpha_lr = 3e-3;
  // The maths in float32, as policy files act: a bfloat16 encoder (the default on CPUs
  // with AVX512-BF16) acts a little differently from the float32 policy it saves.
  c.encoder_precision = Precision::float32;
  return c;
}

ReplayBuffer random_buffer(std::uint64_t seed) {
  ReplayBuffer buffer({kObs.signal_length, kObs.feature_dim, 2, 0}, 2000, 1);
  Rng rng(seed);
  std::vector<float> s(kObs.signal_length), f(kObs.feature_dim), a(2);
  const auto obs = [&] {
    for (float& v : s) v = static_cast<float>(rng.uniform(-0.5, 0.5));
    for (float& v : f) v = static_cast<float>(rng.uniform(-0.5, 0.5));
    return ObservationView{s, f, {}};
  };
  buffer.begin_episode(0, obs());
  for (int t = 0; t < 500; ++t) {
    for (float& v : a) v = static_cast<float>(rng.uniform(-1, 1));
    buffer.add_step(0, a, static_cast<float>(a[0]), t % 50 == 49, obs(), t % 50 == 49);
    if (t % 50 == 49) buffer.begin_episode(0, obs());
  }
  return buffer;
}

Sac trained_for_five_updates(std::uint64_t buffer_seed, std::uint64_t rng_seed) {
  const ReplayBuffer buffer = random_buffer(buffer_seed);
  Sac sac(kObs, 2, small_config(), 1);
  Rng rng(rng_seed);
  for (int i = 0; i < 5; ++i) sac.update(buffer.sample(32, rng), rng);
  return sac;
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("hrlnav_sac_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Sac, ABadSettingIsRefusedByName) {
  const std::vector<std::pair<std::function<void(SacConfig&)>, std::string>> cases = {
      {[](SacConfig& c) { c.batch_size = 0; }, "batch_size"},
      {[](SacConfig& c) { c.gamma = 1.5; }, "gamma"},
      {[](SacConfig& c) { c.tau = 0; }, "tau"},
      {[](SacConfig& c) { c.initial_alpha = -1; }, "initial_alpha"},
      {[](SacConfig& c) { c.anchor_weight = -1; }, "anchor_weight"},
      {[](SacConfig& c) { c.anchor_decay_updates = -1; }, "anchor_decay_updates"},
  };
  for (const auto& [spoil, field] : cases) {
    SacConfig c = small_config();
    spoil(c);
    try {
      Sac sac(kObs, 2, c, 1);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("SAC: " + field + " must be"), std::string::npos) << e.what();
    }
  }
}

TEST(Sac, EntropyTuningMovesAlphaTowardsTheTarget) {
  const ReplayBuffer buffer = random_buffer(1);
  // A target entropy far above what the policy has: alpha must grow (more
  // exploration bonus); far below: alpha must shrink.
  for (const double target : {50.0, -50.0}) {
    SacConfig c = small_config();
    c.target_entropy = target;
    Sac sac(kObs, 2, c, 1);
    Rng rng(2);
    const double before = sac.alpha();
    for (int i = 0; i < 20; ++i) sac.update(buffer.sample(c.batch_size, rng), rng);
    if (target > 0) {
      EXPECT_GT(sac.alpha(), before * 1.02);
    } else {
      EXPECT_LT(sac.alpha(), before / 1.02);
    }
  }
}

TEST(Sac, TargetCriticFollowsByPolyakAveraging) {
  SacConfig c = small_config();
  c.tau = 0.1;
  Sac sac(kObs, 2, c, 1);
  EXPECT_EQ(fingerprint(*sac.target_critic()), fingerprint(*sac.critic()));
  std::vector<torch::Tensor> target_before;
  for (const auto& p : sac.target_critic()->parameters()) target_before.push_back(p.detach().clone());
  const ReplayBuffer buffer = random_buffer(2);
  Rng rng(3);
  sac.update(buffer.sample(c.batch_size, rng), rng);
  const auto critic = sac.critic()->parameters(), target = sac.target_critic()->parameters();
  for (std::size_t i = 0; i < target.size(); ++i) {
    EXPECT_TRUE(torch::allclose(target[i], 0.9 * target_before[i] + 0.1 * critic[i], 1e-5, 1e-6)) << i;
    EXPECT_FALSE(target[i].requires_grad());
  }
}

TEST(Sac, AMultiStepSamplesDiscountReplacesGamma) {
  // A discount of 0 bootstraps nothing: the update is the one for a terminal sample;
  // the learner's gamma with the discount undefined is the one-step update.
  const ReplayBuffer buffer = random_buffer(7);
  Rng draw(8);
  const TransitionBatch base = buffer.sample(32, draw);
  TransitionBatch terminal = base, no_discount = base, gamma = base;
  terminal.terminal = torch::ones_like(base.terminal);
  no_discount.discount = torch::zeros_like(base.reward);
  gamma.discount = torch::full_like(base.reward, 0.99);
  const auto critic_after = [](const TransitionBatch& b) {
    Sac sac(kObs, 2, small_config(), 1);
    Rng rng(9);
    sac.update(b, rng);
    return fingerprint(*sac.critic());
  };
  EXPECT_EQ(critic_after(no_discount), critic_after(terminal));
  EXPECT_EQ(critic_after(gamma), critic_after(base));
  EXPECT_NE(critic_after(base), critic_after(terminal));
}

TEST(Sac, LearnsQValuesOfAKnownProblem) {
  // One-step problem (every transition terminal), reward = first action: the
  // critic's Q(s, a) must approach a[0], and the actor must push a[0] towards 1.
  ReplayBuffer buffer({kObs.signal_length, kObs.feature_dim, 2, 0}, 5000, 1);
  Rng data(4);
  std::vector<float> s(kObs.signal_length, 0.1F), f(kObs.feature_dim, 0.2F), a(2);
  buffer.begin_episode(0, {s, f, {}});
  for (int t = 0; t < 2000; ++t) {
    for (float& v : a) v = static_cast<float>(data.uniform(-1, 1));
    buffer.add_step(0, a, a[0], true, {s, f, {}}, true);
    buffer.begin_episode(0, {s, f, {}});
  }
  SacConfig c = small_config();
  c.initial_alpha = 0.01;
  c.auto_entropy = false;
  Sac sac(kObs, 2, c, 5);
  Rng rng(6);
  for (int i = 0; i < 400; ++i) sac.update(buffer.sample(64, rng), rng);
  const torch::Tensor action =
      sac.act(torch::full({1, kObs.signal_length}, 0.1), torch::full({1, kObs.feature_dim}, 0.2), true, rng);
  EXPECT_GT(action[0][0].item<float>(), 0.8F);
}

TEST(Sac, CheckpointRoundTripGivesBitIdenticalActions) {
  const auto dir = temp_dir("roundtrip");
  Sac sac = trained_for_five_updates(3, 4);
  sac.save(dir / "ckpt.pt", {{"note", "hello"}});
  sac.save_policy(dir / "policy.pt", {{"kind", "test"}});

  Sac restored(kObs, 2, small_config(), 99);  // different initial weights
  EXPECT_EQ(restored.load(dir / "ckpt.pt").at("note"), "hello");
  EXPECT_EQ(restored.updates(), 5);
  EXPECT_DOUBLE_EQ(restored.alpha(), sac.alpha());
  const torch::Tensor s = torch::rand({7, kObs.signal_length}) - 0.5, f = torch::rand({7, kObs.feature_dim}) - 0.5;
  Rng r1(5), r2(5);
  EXPECT_TRUE(torch::equal(sac.act(s, f, true, r1), restored.act(s, f, true, r2)));
  EXPECT_TRUE(torch::equal(sac.act(s, f, false, r1), restored.act(s, f, false, r2)));

  const Policy policy = Policy::load(dir / "policy.pt");
  EXPECT_EQ(policy.info().at("kind"), "test");
  EXPECT_TRUE(torch::equal(policy.act(s, f), sac.act(s, f, true, r1)));
  EXPECT_EQ(policy.fingerprint(), fingerprint(*sac.actor()));
  EXPECT_EQ(Policy::load(dir / "ckpt.pt").fingerprint(), policy.fingerprint());  // a training checkpoint works too
  std::filesystem::remove_all(dir);
}

TEST(Sac, ResumedTrainingContinuesTheSameRun) {
  const auto dir = temp_dir("resume");
  const ReplayBuffer buffer = random_buffer(4);
  const auto state_of = [](const Rng& rng) {
    const Rng::State s = rng.state();
    return nlohmann::json{
        {"w", {s.words[0], s.words[1], s.words[2], s.words[3]}}, {"spare", s.spare}, {"has", s.has_spare}};
  };
  // Uninterrupted: 10 updates.
  Sac straight(kObs, 2, small_config(), 1);
  Rng rng_a(7);
  for (int i = 0; i < 10; ++i) straight.update(buffer.sample(32, rng_a), rng_a);
  // Interrupted after 4, saved with its generator, resumed in a fresh object.
  Sac first(kObs, 2, small_config(), 1);
  Rng rng_b(7);
  for (int i = 0; i < 4; ++i) first.update(buffer.sample(32, rng_b), rng_b);
  first.save(dir / "ckpt.pt", {{"rng", state_of(rng_b)}});
  Sac second(kObs, 2, small_config(), 2);
  const nlohmann::json state = second.load(dir / "ckpt.pt");
  Rng::State s{};
  for (int i = 0; i < 4; ++i) s.words[i] = state["rng"]["w"][i].get<std::uint64_t>();
  s.spare = state["rng"]["spare"].get<double>();
  s.has_spare = state["rng"]["has"].get<bool>();
  Rng rng_c;
  rng_c.set_state(s);
  for (int i = 0; i < 6; ++i) second.update(buffer.sample(32, rng_c), rng_c);
  EXPECT_EQ(fingerprint(*second.actor()), fingerprint(*straight.actor()));
  EXPECT_EQ(fingerprint(*second.critic()), fingerprint(*straight.critic()));
  EXPECT_EQ(fingerprint(*second.target_critic()), fingerprint(*straight.target_critic()));
  EXPECT_DOUBLE_EQ(second.alpha(), straight.alpha());
  std::filesystem::remove_all(dir);
}

TEST(Sac, CriticOnlyUpdatesHoldTheActorAndAlpha) {
  const ReplayBuffer buffer = random_buffer(8);
  Sac sac(kObs, 2, small_config(), 1);
  Rng rng(2);
  const std::string actor_before = fingerprint(*sac.actor());
  const std::string critic_before = fingerprint(*sac.critic());
  const std::string target_before = fingerprint(*sac.target_critic());
  const double alpha_before = sac.alpha();
  for (int i = 0; i < 5; ++i) {
    const UpdateMetrics m = sac.update(buffer.sample(32, rng), rng, false);
    EXPECT_GT(m.critic_loss, 0.0);
    EXPECT_EQ(m.actor_loss, 0.0);
  }
  EXPECT_EQ(sac.updates(), 5);
  EXPECT_EQ(fingerprint(*sac.actor()), actor_before);
  EXPECT_EQ(sac.alpha(), alpha_before);
  EXPECT_NE(fingerprint(*sac.critic()), critic_before);
  EXPECT_NE(fingerprint(*sac.target_critic()), target_before);
  sac.update(buffer.sample(32, rng), rng);  // a full update moves the actor again
  EXPECT_NE(fingerprint(*sac.actor()), actor_before);
  EXPECT_NE(sac.alpha(), alpha_before);
}

TEST(Sac, LoadActorStartsFromAPolicyFilesWeights) {
  const auto dir = temp_dir("load_actor");
  Sac trained = trained_for_five_updates(9, 3);
  trained.save_policy(dir / "policy.pt", {{"kind", "test"}});
  trained.save(dir / "ckpt.pt", {{"policy_info", {{"kind", "from checkpoint"}}}});

  Sac fresh(kObs, 2, small_config(), 42);
  const std::string critic_before = fingerprint(*fresh.critic());
  EXPECT_EQ(fresh.load_actor(dir / "policy.pt").at("kind"), "test");
  EXPECT_EQ(fingerprint(*fresh.actor()), fingerprint(*trained.actor()));
  EXPECT_EQ(fingerprint(*fresh.critic()), critic_before);  // only the actor
  EXPECT_EQ(fresh.updates(), 0);
  const torch::Tensor s = torch::rand({4, kObs.signal_length}) - 0.5, f = torch::rand({4, kObs.feature_dim}) - 0.5;
  Rng r1(1), r2(1);
  EXPECT_TRUE(torch::equal(fresh.act(s, f, true, r1), trained.act(s, f, true, r2)));
  Sac from_checkpoint(kObs, 2, small_config(), 43);
  EXPECT_EQ(from_checkpoint.load_actor(dir / "ckpt.pt").at("kind"), "from checkpoint");
  EXPECT_EQ(fingerprint(*from_checkpoint.actor()), fingerprint(*trained.actor()));

  Sac other_features({kObs.signal_length, 5}, 2, small_config(), 1);
  const std::string p = (dir / "policy.pt").string();
  testing::expect_input_error([&] { other_features.load_actor(dir / "policy.pt"); }, p, "feature_dim", "5 features");
  testing::expect_input_error([&] { fresh.load_actor(dir / "none.pt"); }, (dir / "none.pt").string(), "file",
                              "missing");
  std::filesystem::remove_all(dir);
}

TEST(Sac, AnAnchorKeepsAFineTunedActorNearTheLoadedOne) {
  const auto dir = temp_dir("anchor");
  Sac source = trained_for_five_updates(10, 5);
  source.save_policy(dir / "policy.pt", {});
  const ReplayBuffer buffer = random_buffer(11);
  const torch::Tensor s = torch::rand({64, kObs.signal_length}) - 0.5, f = torch::rand({64, kObs.feature_dim}) - 0.5;
  Rng act_rng(1);
  const torch::Tensor start = source.act(s, f, true, act_rng);
  double drift[2] = {0, 0};
  for (int anchored = 0; anchored < 2; ++anchored) {
    SacConfig c = small_config();
    c.anchor_weight = anchored ? 50.0 : 0.0;
    Sac tuned(kObs, 2, c, 7);
    tuned.load_actor(dir / "policy.pt");
    Rng rng(8);
    UpdateMetrics m;
    for (int i = 0; i < 60; ++i) m = tuned.update(buffer.sample(32, rng), rng);
    EXPECT_EQ(m.anchor_loss > 0.0, anchored == 1);
    drift[anchored] = (tuned.act(s, f, true, act_rng) - start).abs().mean().item<double>();
    if (anchored) {  // the anchor travels with the checkpoint: a resumed run is the same run
      tuned.save(dir / "ckpt.pt", {});
      Sac resumed(kObs, 2, c, 9);
      resumed.load(dir / "ckpt.pt");
      Rng r1(3), r2(3);
      const TransitionBatch batch = buffer.sample(32, r1);
      (void)buffer.sample(32, r2);
      EXPECT_DOUBLE_EQ(resumed.update(batch, r2).anchor_loss, tuned.update(batch, r1).anchor_loss);
    }
  }
  EXPECT_GT(drift[0], 0.0);
  EXPECT_LT(drift[1], 0.5 * drift[0]) << "unanchored drift " << drift[0] << ", anchored " << drift[1];
  std::filesystem::remove_all(dir);
}

TEST(Sac, ADecayingAnchorLetsGoOverItsUpdatesAndCountsOnAfterAResume) {
  const auto dir = temp_dir("anchor_decay");
  Sac source = trained_for_five_updates(10, 5);
  source.save_policy(dir / "policy.pt", {});
  const ReplayBuffer buffer = random_buffer(11);
  SacConfig c = small_config();
  c.anchor_weight = 4.0;
  c.anchor_decay_updates = 10;
  Sac tuned(kObs, 2, c, 7);
  tuned.load_actor(dir / "policy.pt");
  Rng rng(8);
  for (int i = 0; i < 3; ++i) (void)tuned.update(buffer.sample(32, rng), rng, false);  // critics alone
  EXPECT_EQ(tuned.actor_updates(), 0);
  EXPECT_DOUBLE_EQ(tuned.current_anchor_weight(), 4.0);  // the critics' updates do not count
  UpdateMetrics m;
  for (int i = 0; i < 5; ++i) m = tuned.update(buffer.sample(32, rng), rng);
  EXPECT_GT(m.anchor_loss, 0.0);  // (0 at the first, where the actor is still the anchor)
  EXPECT_EQ(tuned.actor_updates(), 5);
  EXPECT_DOUBLE_EQ(tuned.current_anchor_weight(), 2.0);
  tuned.save(dir / "ckpt.pt", {});
  Sac resumed(kObs, 2, c, 9);
  resumed.load(dir / "ckpt.pt");
  EXPECT_EQ(resumed.actor_updates(), 5);
  EXPECT_EQ(resumed.updates(), 8);
  for (int i = 0; i < 5; ++i) (void)resumed.update(buffer.sample(32, rng), rng);
  EXPECT_DOUBLE_EQ(resumed.current_anchor_weight(), 0.0);
  EXPECT_EQ(resumed.update(buffer.sample(32, rng), rng).anchor_loss, 0.0);
  (void)resumed.update(buffer.sample(32, rng), rng);
  EXPECT_DOUBLE_EQ(resumed.current_anchor_weight(), 0.0);  // stays at 0, never negative
  std::filesystem::remove_all(dir);
}

TEST(Sac, UpdatesReportHowFarThePolicyHasRunIntoItsBounds) {
  const ReplayBuffer buffer = random_buffer(3);
  Sac sac(kObs, 2, small_config(), 1);
  Rng rng(4);
  const UpdateMetrics fresh = sac.update(buffer.sample(32, rng), rng);
  EXPECT_LT(fresh.saturated_share, 0.05) << "a new actor's means sit near 0";
  EXPECT_GE(fresh.pre_tanh_abs_mean, 0.0);
  // Push the mean head's biases far out: every action component pins to a bound.
  {
    torch::NoGradGuard no_grad;
    for (auto& p : sac.actor()->named_parameters()) {
      if (p.key().find("out_b") != std::string::npos) p.value().narrow(0, 0, 2).fill_(8.0);
    }
  }
  const UpdateMetrics pinned = sac.update(buffer.sample(32, rng), rng);
  EXPECT_GT(pinned.saturated_share, 0.95);
  EXPECT_GT(pinned.pre_tanh_abs_mean, 5.0);
}

SacConfig shared_config() {
  SacConfig c = small_config();
  c.shared_encoder = true;
  return c;
}

TEST(Sac, ASharedEncoderServesBothCriticsAndTheActorReadsItDetached) {
  const ReplayBuffer buffer = random_buffer(6);
  Sac sac(kObs, 2, shared_config(), 1);
  const auto weights = [](torch::nn::Module& m) {
    std::int64_t n = 0;
    for (const auto& p : m.parameters()) n += p.numel();
    return n;
  };
  EXPECT_EQ(weights(*sac.critic()), parameter_count(2, kObs, kObs.feature_dim + 2, 1, shared_config().network, true));
  EXPECT_LT(weights(*sac.critic()), parameter_count(2, kObs, kObs.feature_dim + 2, 1, shared_config().network));
  const auto actor_encoder_is_the_critics = [&] {
    auto actor = sac.actor()->named_parameters();
    auto critic = sac.critic()->named_parameters();
    for (const char* name : {"m0_conv1_w", "m0_conv1_b", "m0_conv2_w", "m0_conv2_b", "m0_enc_w", "m0_enc_b"}) {
      if (!torch::equal(actor[name], critic[name])) return false;
    }
    return true;
  };
  EXPECT_TRUE(actor_encoder_is_the_critics());
  // The same first update with and without the actor's step: the critics must learn
  // the same, bit for bit (the actor's loss never reaches the shared encoder).
  Sac critics_only(kObs, 2, shared_config(), 1);
  const std::string critic_before = fingerprint(*sac.critic());
  Rng r1(10), r2(10);
  const TransitionBatch batch = buffer.sample(32, r1);
  (void)buffer.sample(32, r2);
  sac.update(batch, r1, true);
  critics_only.update(batch, r2, false);
  EXPECT_NE(fingerprint(*sac.critic()), critic_before);
  EXPECT_EQ(fingerprint(*sac.critic()), fingerprint(*critics_only.critic()));
  EXPECT_NE(fingerprint(*sac.actor()), fingerprint(*critics_only.actor()));  // the head did learn
  // The actor's encoder follows the critics' through every update.
  for (int i = 0; i < 3; ++i) {
    sac.update(buffer.sample(32, r1), r1);
    EXPECT_TRUE(actor_encoder_is_the_critics()) << "update " << i;
  }
}

TEST(Sac, ASharedEncodersCheckpointResumesAndItsPolicyDeploysAsBefore) {
  const auto dir = temp_dir("shared");
  const ReplayBuffer buffer = random_buffer(3);
  Sac sac(kObs, 2, shared_config(), 1);
  Rng rng(4);
  for (int i = 0; i < 5; ++i) sac.update(buffer.sample(32, rng), rng);
  sac.save(dir / "ckpt.pt", {});
  sac.save_policy(dir / "policy.pt", {});
  Sac restored(kObs, 2, shared_config(), 9);
  restored.load(dir / "ckpt.pt");
  EXPECT_EQ(fingerprint(*restored.critic()), fingerprint(*sac.critic()));
  EXPECT_EQ(fingerprint(*restored.actor()), fingerprint(*sac.actor()));
  const torch::Tensor s = torch::rand({7, kObs.signal_length}) - 0.5, f = torch::rand({7, kObs.feature_dim}) - 0.5;
  EXPECT_TRUE(torch::equal(Policy::load(dir / "policy.pt").act(s, f), sac.act(s, f, true, rng)));
  // Critics of the other kind are refused by name, both ways.
  const std::string g = (dir / "ckpt.pt").string();
  Sac separate(kObs, 2, small_config(), 1);
  testing::expect_input_error([&] { separate.load(dir / "ckpt.pt"); }, g, "shared_encoder", "into separate critics");
  separate.save(dir / "separate.pt", {});
  testing::expect_input_error([&] { restored.load(dir / "separate.pt"); }, (dir / "separate.pt").string(),
                              "shared_encoder", "into shared critics");
  std::filesystem::remove_all(dir);
}

TEST(Sac, CorruptOrMismatchedCheckpointsAreClearErrors) {
  const auto dir = temp_dir("bad");
  Sac sac(kObs, 2, small_config(), 1);
  const auto good = dir / "ckpt.pt";
  sac.save(good, {});
  const std::string g = good.string();

  Sac wider(kObs, 3, small_config(), 1);
  testing::expect_input_error([&] { wider.load(good); }, g, "action_dim", "3 actions");
  Sac other_obs({kObs.signal_length, 5}, 2, small_config(), 1);
  testing::expect_input_error([&] { other_obs.load(good); }, g, "feature_dim", "5 features");
  SacConfig bigger = small_config();
  bigger.network.hidden = 32;
  Sac other_net(kObs, 2, bigger, 1);
  testing::expect_input_error([&] { other_net.load(good); }, g, "hidden", "hidden 32");

  const auto missing = dir / "none.pt";
  testing::expect_input_error([&] { sac.load(missing); }, missing.string(), "file", "missing");
  const auto truncated = dir / "truncated.pt";
  std::filesystem::copy_file(good, truncated);
  std::filesystem::resize_file(truncated, std::filesystem::file_size(good) / 3);
  testing::expect_input_error([&] { sac.load(truncated); }, truncated.string(), "file", "truncated");
  testing::expect_input_error([&] { (void)Policy::load(truncated); }, truncated.string(), "file", "truncated");
  const auto text = dir / "text.pt";
  std::ofstream(text) << "weights: none\n";
  testing::expect_input_error([&] { sac.load(text); }, text.string(), "file", "text");

  // The policy file is not a training checkpoint.
  sac.save_policy(dir / "policy.pt", {});
  testing::expect_input_error([&] { sac.load(dir / "policy.pt"); }, (dir / "policy.pt").string(), "kind", "policy");
  // A failed load leaves no temporary files behind and the object usable.
  Rng rng(1);
  EXPECT_NO_THROW(sac.act(torch::zeros({1, kObs.signal_length}), torch::zeros({1, kObs.feature_dim}), true, rng));
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hrlnav::learn
