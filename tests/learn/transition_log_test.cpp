#include "hrlnav/learn/transition_log.hpp"

#include <gtest/gtest.h>

#include <torch/torch.h>

#include "hrlnav/learn/networks.hpp"
#include "support/expect_input_error.hpp"
#include "support/replay_samples.hpp"

namespace hrlnav::learn {
namespace {

const ReplayLayout kLayout{5, 3, 2, 2};

/// A few episodes of made-up steps in streams 0 and 1, written to `sink`: scans that
/// are not float16 numbers (the log must round them as the buffer does), an episode
/// left open at the end.
void write_steps(TransitionSink& sink, Rng& rng) {
  std::vector<float> signal(5), features(3), achieved(2), action(2);
  const auto view = [&] {
    for (float& x : signal) x = static_cast<float>(rng.uniform(0, 6));
    for (float& x : features) x = static_cast<float>(rng.uniform(-1, 1));
    for (float& x : achieved) x = static_cast<float>(rng.uniform(-5, 5));
    return ObservationView{signal, features, achieved};
  };
  for (int stream = 0; stream < 2; ++stream) {
    for (int episode = 0; episode < 3; ++episode) {
      sink.begin_episode(stream, view());
      const int length = 4 + episode;
      for (int t = 0; t < length; ++t) {
        for (float& x : action) x = static_cast<float>(rng.uniform(-1, 1));
        const bool last = t == length - 1 && episode < 2;
        sink.add_step(stream, action, static_cast<float>(rng.uniform(-1, 1)), last && episode == 0, view(), last);
      }
    }
  }
}

TEST(TransitionLog, ReplayedFromItsBytesLeavesTheBufferAsTheDirectWritesDo) {
  ReplayBuffer direct(kLayout, 400, 4), replayed(kLayout, 400, 4);
  Rng rng_direct(3), rng_log(3);
  // The direct writes go to streams 2 and 3: the log replays them with an offset.
  struct Offset : TransitionSink {
    ReplayBuffer& buffer;
    explicit Offset(ReplayBuffer& b) : buffer(b) {}
    void begin_episode(int s, const ObservationView& o) override { buffer.begin_episode(s + 2, o); }
    void add_step(int s, std::span<const float> a, float r, bool t, const ObservationView& n, bool over) override {
      buffer.add_step(s + 2, a, r, t, n, over);
    }
  } offset(direct);
  write_steps(offset, rng_direct);
  TransitionLog log(kLayout);
  write_steps(log, rng_log);
  EXPECT_EQ(log.steps(), 2 * (4 + 5 + 6));
  const std::vector<std::uint8_t> bytes = log.to_bytes();
  TransitionLog::from_bytes(bytes, kLayout, "rank 1").replay_into(replayed, 2);
  testing::expect_same_samples(direct, replayed);
  log.clear();
  EXPECT_EQ(log.steps(), 0);
  EXPECT_LT(log.to_bytes().size(), 64U);
}

TEST(TransitionLog, BytesOfAnotherLayoutOrCutShortAreRefusedNamingTheField) {
  TransitionLog log(kLayout);
  Rng rng(1);
  write_steps(log, rng);
  const std::vector<std::uint8_t> bytes = log.to_bytes();
  testing::expect_input_error(
      [&] {
        (void)TransitionLog::from_bytes(bytes, {5, 4, 2, 2}, "rank 1");
      },
      "rank 1", "layout", "another feature width");
  const std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 7);
  testing::expect_input_error([&] { (void)TransitionLog::from_bytes(cut, kLayout, "rank 1"); }, "rank 1", "action",
                              "truncated");
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  testing::expect_input_error([&] { (void)TransitionLog::from_bytes(longer, kLayout, "rank 1"); }, "rank 1", "size",
                              "a byte too many");
  std::vector<std::uint8_t> other = bytes;
  other[0] ^= 0xff;
  testing::expect_input_error([&] { (void)TransitionLog::from_bytes(other, kLayout, "rank 1"); }, "rank 1", "magic",
                              "not a log");
}

TEST(ParameterBytes, CarryOneNetworksWeightsIntoAnotherOfTheSameShape) {
  EnsembleNet a(1, ObservationShape{64, 3}, 3, 4, NetworkShape{4, 8, 8});
  EnsembleNet b(1, ObservationShape{64, 3}, 3, 4, NetworkShape{4, 8, 8});
  {
    torch::NoGradGuard no_grad;
    for (torch::Tensor& p : b->parameters()) p.add_(0.5);
  }
  ASSERT_NE(fingerprint(*a), fingerprint(*b));
  load_parameter_bytes(*b, parameter_bytes(*a));
  EXPECT_EQ(fingerprint(*a), fingerprint(*b));
  EnsembleNet wider(1, ObservationShape{64, 3}, 3, 4, NetworkShape{4, 8, 16});
  EXPECT_THROW(load_parameter_bytes(*wider, parameter_bytes(*a)), std::invalid_argument);
}

}  // namespace
}  // namespace hrlnav::learn
