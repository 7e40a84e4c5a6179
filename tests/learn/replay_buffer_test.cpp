#include "hrlnav/learn/replay_buffer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <torch/torch.h>

#include "support/expect_input_error.hpp"
#include "support/replay_samples.hpp"

namespace hrlnav::learn {
namespace {

// Observations that identify themselves: signal[0] = the step's id (exact in
// float16 up to 2048), features[0] = id, achieved = (episode, step).
struct Recorder {
  ReplayLayout layout{4, 2, 1, 2};
  std::vector<float> signal = std::vector<float>(4), features = std::vector<float>(2), achieved = std::vector<float>(2);
  ObservationView obs(float id, float episode, float step) {
    signal.assign(4, id);
    features = {id, -id};
    achieved = {episode, step};
    return {signal, features, achieved};
  }
};

/// Fills `buffer` with `episodes` episodes of `length` steps in stream `stream`;
/// the step's reward is its id, the last step of each episode is terminal.
void fill(ReplayBuffer& buffer, Recorder& r, int stream, int episodes, int length, float& next_id) {
  for (int e = 0; e < episodes; ++e) {
    buffer.begin_episode(stream, r.obs(next_id++, static_cast<float>(e), 0));
    for (int t = 0; t < length; ++t) {
      const float action[1] = {next_id - 1};
      const float id = next_id++;
      buffer.add_step(stream, action, next_id - 2, t == length - 1,
                      r.obs(id, static_cast<float>(e), static_cast<float>(t + 1)), t == length - 1);
    }
  }
}

TEST(ReplayBuffer, StoresEachObservationOnceAndPairsItWithTheNext) {
  Recorder r;
  ReplayBuffer buffer(r.layout, 1000, 1);
  float id = 0;
  fill(buffer, r, 0, 3, 10, id);
  EXPECT_EQ(buffer.transitions(), 30);  // 33 observations stored, 30 transitions between them
  Rng rng(1);
  const TransitionBatch b = buffer.sample(500, rng);
  for (int i = 0; i < 500; ++i) {
    const float obs_id = b.features[i][0].item<float>();
    EXPECT_EQ(b.next_features[i][0].item<float>(), obs_id + 1) << "next observation is the next row";
    EXPECT_EQ(b.signal[i][3].item<float>(), obs_id);
    EXPECT_EQ(b.next_signal[i][0].item<float>(), obs_id + 1);
    EXPECT_EQ(b.action[i][0].item<float>(), obs_id);
    EXPECT_EQ(b.reward[i].item<float>(), obs_id);
    // Each episode is 11 rows; its last transition (rows 9 -> 10 of it) is terminal.
    const int within = static_cast<int>(obs_id) % 11;
    EXPECT_NE(within, 10) << "the episode's last observation has no transition";
    EXPECT_EQ(b.terminal[i].item<float>(), within == 9 ? 1.0F : 0.0F);
  }
}

TEST(ReplayBuffer, MultiStepSamplesSumTheirEpisodesRewardsAndStopAtItsEnd) {
  Recorder r;
  ReplayBuffer buffer(r.layout, 1000, 2);
  float id = 0;
  fill(buffer, r, 0, 3, 10, id);  // stream 0: three episodes ending in a terminal step
  // Stream 1: an episode cut off by the time limit after 5 steps, then one still running (4 steps).
  const float first_truncated = id;
  for (int e = 0; e < 2; ++e) {
    buffer.begin_episode(1, r.obs(id++, 10.0F + static_cast<float>(e), 0));
    const int length = e == 0 ? 5 : 4;
    for (int t = 0; t < length; ++t) {
      const float action[1] = {id - 1};
      const float next = id++;
      buffer.add_step(1, action, next - 1, false, r.obs(next, 10.0F + static_cast<float>(e), static_cast<float>(t + 1)),
                      e == 0 && t == length - 1);
    }
  }
  const double gamma = 0.5;
  Rng one(4), three(4);
  const TransitionBatch b1 = buffer.sample(600, one);
  const TransitionBatch b = buffer.sample(600, three, nullptr, {3, gamma});
  EXPECT_TRUE(torch::equal(b.features, b1.features)) << "the same transitions are drawn";
  EXPECT_FALSE(b1.discount.defined());
  ASSERT_TRUE(b.discount.defined());
  for (int i = 0; i < 600; ++i) {
    const float x = b.features[i][0].item<float>();
    // Transitions left in the sample's episode, counting its own, and whether it ends terminal.
    int left = 0;
    bool ends_terminal = false;
    if (x < first_truncated) {
      left = 10 - static_cast<int>(x) % 11;
      ends_terminal = true;
    } else if (x < first_truncated + 6) {
      left = 5 - static_cast<int>(x - first_truncated);  // the truncated episode: bootstraps at its end
    } else {
      left = 4 - static_cast<int>(x - first_truncated - 6);  // still running: as far as it has got
    }
    const int k = std::min(3, left);
    double sum = 0.0;
    for (int j = 0; j < k; ++j) sum += std::pow(gamma, j) * (x + static_cast<float>(j));
    EXPECT_FLOAT_EQ(b.reward[i].item<float>(), static_cast<float>(sum)) << "obs " << x;
    EXPECT_EQ(b.next_features[i][0].item<float>(), x + static_cast<float>(k)) << "obs " << x;
    EXPECT_EQ(b.next_signal[i][0].item<float>(), x + static_cast<float>(k)) << "obs " << x;
    EXPECT_EQ(b.terminal[i].item<float>(), ends_terminal && k == left ? 1.0F : 0.0F) << "obs " << x;
    EXPECT_FLOAT_EQ(b.discount[i].item<float>(), static_cast<float>(std::pow(gamma, k))) << "obs " << x;
  }
  EXPECT_THROW(buffer.sample(1, one, nullptr, {0, gamma}), std::invalid_argument);
}

TEST(ReplayBuffer, AMillionPaperTransitionsFitInAboutAGigabyte) {
  const ReplayBuffer buffer({512, 9, 2, 0}, 16, 1);
  EXPECT_LE(buffer.bytes_per_row(), 1100U);  // 512 rays in float16 = 1024 bytes
}

TEST(ReplayBuffer, StoresSignalsAsHalfPrecision) {
  ReplayBuffer buffer({3, 1, 1, 0}, 100, 1);
  const std::vector<float> signal = {0.1F, -0.4999F, 5.0F}, features = {0.1F};
  buffer.begin_episode(0, {signal, features, {}});
  const float a[1] = {0};
  buffer.add_step(0, a, 0, false, {signal, features, {}}, false);
  Rng rng(1);
  const TransitionBatch b = buffer.sample(1, rng);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.signal[0][k].item<float>(), signal[k], 2e-3 * std::abs(signal[k]) + 1e-4);
  EXPECT_EQ(b.features[0][0].item<float>(), 0.1F);  // features stay float32
}

TEST(ReplayBuffer, RingOverwritesTheOldestAndNeverPairsAcrossTheGap) {
  Recorder r;
  ReplayBuffer buffer(r.layout, 50, 1);
  float id = 0;
  fill(buffer, r, 0, 20, 10, id);  // 220 rows into a ring of 50
  EXPECT_LE(buffer.transitions(), 49);
  Rng rng(2);
  const TransitionBatch b = buffer.sample(400, rng);
  for (int i = 0; i < 400; ++i) {
    const float obs_id = b.features[i][0].item<float>();
    EXPECT_GE(obs_id, id - 50) << "only the newest 50 rows remain";
    EXPECT_EQ(b.next_features[i][0].item<float>(), obs_id + 1);
  }
}

TEST(ReplayBuffer, SamplesStreamsInProportionToTheirData) {
  Recorder r;
  ReplayBuffer buffer(r.layout, 4000, 2);
  float id = 0;
  fill(buffer, r, 0, 30, 10, id);  // 300 transitions, ids < 330
  const float split = id;
  fill(buffer, r, 1, 10, 10, id);  // 100 transitions
  Rng rng(3);
  const TransitionBatch b = buffer.sample(4000, rng);
  const double from_second = (b.features.select(1, 0) >= split).to(torch::kDouble).mean().item<double>();
  EXPECT_NEAR(from_second, 0.25, 0.03);
}

TEST(ReplayBuffer, HindsightGoalsComeFromLaterInTheSameEpisode) {
  Recorder r;
  ReplayBuffer buffer(r.layout, 1000, 1);
  float id = 0;
  fill(buffer, r, 0, 5, 10, id);
  GoalRelabelling her;
  her.ratio = 0.8;
  her.goal_dim = 2;
  // Task: features[1] := the goal's step; reward -1 unless the next step is the goal's.
  her.relabel_features = [](const torch::Tensor& f, const torch::Tensor&, const torch::Tensor& goal) {
    torch::Tensor out = f.clone();
    out.select(1, 1).copy_(goal.select(1, 1));
    return out;
  };
  her.reward = [](const RelabelledTransitions& t) {
    EXPECT_TRUE(torch::equal(t.reward, t.features.select(1, 0))) << "the hook sees the stored rewards";
    const torch::Tensor reached = (t.next_achieved.select(1, 1) == t.goal.select(1, 1)).to(torch::kFloat);
    return std::make_pair(reached - 1.0, reached);
  };
  Rng rng(4);
  const int n = 5000;
  const TransitionBatch b = buffer.sample(n, rng, &her);
  int relabelled = 0;
  for (int i = 0; i < n; ++i) {
    const float obs_id = b.features[i][0].item<float>();
    const int step = static_cast<int>(obs_id) % 11;  // step of the observation within its episode
    if (!b.relabelled[i].item<bool>()) {
      EXPECT_EQ(b.features[i][1].item<float>(), -obs_id);
      EXPECT_EQ(b.reward[i].item<float>(), obs_id);
      continue;
    }
    ++relabelled;
    const float goal_step = b.features[i][1].item<float>();
    EXPECT_GT(goal_step, step) << "future strategy: a later step";
    EXPECT_LE(goal_step, 10) << "of the same episode";
    EXPECT_EQ(b.next_features[i][1].item<float>(), goal_step) << "both observations get the new goal";
    const bool reached = goal_step == step + 1;
    EXPECT_EQ(b.reward[i].item<float>(), reached ? 0.0F : -1.0F);
    EXPECT_EQ(b.terminal[i].item<float>(), reached ? 1.0F : 0.0F);
  }
  EXPECT_NEAR(relabelled / static_cast<double>(n), 0.8, 0.03);

  // With multi-step targets the relabelled samples stay one-step: their rewards are the new goal's.
  Rng again(4);
  const TransitionBatch m = buffer.sample(n, again, &her, {4, 0.9});
  EXPECT_TRUE(torch::equal(m.relabelled, b.relabelled));
  for (int i = 0; i < n; ++i) {
    if (!m.relabelled[i].item<bool>()) continue;
    EXPECT_EQ(m.reward[i].item<float>(), b.reward[i].item<float>());
    EXPECT_EQ(m.next_features[i][0].item<float>(), m.features[i][0].item<float>() + 1);
    EXPECT_FLOAT_EQ(m.discount[i].item<float>(), 0.9F);
  }
}

TEST(ReplayBuffer, HindsightUsesTheRunningEpisodeToo) {
  Recorder r;
  ReplayBuffer buffer(r.layout, 100, 1);
  buffer.begin_episode(0, r.obs(0, 0, 0));
  const float a[1] = {0};
  for (int t = 0; t < 5; ++t) buffer.add_step(0, a, 0, false, r.obs(t + 1.0F, 0, t + 1.0F), false);
  GoalRelabelling her;
  her.ratio = 1.0;
  her.relabel_features = [](const torch::Tensor& f, const torch::Tensor&, const torch::Tensor& g) {
    torch::Tensor out = f.clone();
    out.select(1, 1).copy_(g.select(1, 1));
    return out;
  };
  her.reward = [](const RelabelledTransitions& t) {
    const auto n = t.next_achieved.size(0);
    return std::make_pair(torch::zeros({n}), torch::zeros({n}));
  };
  Rng rng(5);
  const TransitionBatch b = buffer.sample(300, rng, &her);
  EXPECT_LE(b.features.select(1, 1).max().item<float>(), 5.0F);
  EXPECT_TRUE((b.features.select(1, 1) > b.features.select(1, 0)).all().item<bool>());
}

TEST(ReplayBuffer, SnapshotRoundTripsAndRejectsBadFiles) {
  Recorder r;
  ReplayBuffer buffer(r.layout, 200, 2);
  float id = 0;
  fill(buffer, r, 0, 3, 7, id);
  fill(buffer, r, 1, 2, 5, id);
  const auto dir = std::filesystem::temp_directory_path() / "hrlnav_replay_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "replay.bin";
  buffer.save(file);
  ReplayBuffer copy(r.layout, 200, 2);
  copy.load(file);
  testing::expect_same_samples(buffer, copy);

  // Another layout, a truncated file, a foreign file: clear errors, buffer unchanged.
  ReplayBuffer other({4, 3, 1, 2}, 200, 2);
  testing::expect_input_error([&] { other.load(file); }, file.string(), "feature_dim", "replay.bin");
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  testing::expect_input_error([&] { copy.load(file); }, file.string(), "data", "truncated");
  EXPECT_EQ(copy.transitions(), buffer.transitions());
  std::ofstream(file) << "not a buffer at all";
  testing::expect_input_error([&] { copy.load(file); }, file.string(), "magic", "text");
  std::filesystem::remove_all(dir);
}

TEST(ReplayBuffer, SnapshotHoldsTheFilledRowsOnly) {
  Recorder r;
  ReplayBuffer buffer(r.layout, 200, 2);
  float id = 0;
  fill(buffer, r, 0, 3, 7, id);  // 3 episodes of 8 observations
  fill(buffer, r, 1, 2, 5, id);  // 2 of 6
  const auto dir = std::filesystem::temp_directory_path() / "hrlnav_replay_rows_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "replay.bin";
  buffer.save(file);
  const std::uintmax_t header = 8 + 7 * 8 + 2 * 4 * 8;
  EXPECT_EQ(std::filesystem::file_size(file), header + (24 + 12) * buffer.bytes_per_row());

  // Loaded over a buffer holding more (and other) rows, nothing of those stays.
  ReplayBuffer copy(r.layout, 200, 2);
  float other = 1000;
  fill(copy, r, 1, 9, 9, other);
  copy.load(file);
  testing::expect_same_samples(buffer, copy);
  float next = id;
  fill(buffer, r, 1, 2, 5, id);  // rows the other data had filled: a stale row would count as overwritten
  fill(copy, r, 1, 2, 5, next);
  testing::expect_same_samples(buffer, copy);

  // Once the ring has wrapped, every row is filled and the file is version 1's layout:
  // a version-1 snapshot (a run checkpointed before version 2) loads as it always did.
  fill(buffer, r, 0, 20, 7, id);
  fill(buffer, r, 1, 20, 5, id);
  buffer.save(file);
  EXPECT_EQ(std::filesystem::file_size(file), header + buffer.capacity() * buffer.bytes_per_row());
  {
    std::fstream patch(file, std::ios::in | std::ios::out | std::ios::binary);
    const std::int64_t version = 1;
    patch.seekp(8);
    patch.write(reinterpret_cast<const char*>(&version), sizeof version);
  }
  copy.load(file);
  testing::expect_same_samples(buffer, copy);
  std::filesystem::remove_all(dir);
}

TEST(ReplayBuffer, RefusesMisuse) {
  Recorder r;
  ReplayBuffer buffer(r.layout, 100, 1);
  Rng rng(1);
  EXPECT_THROW(buffer.sample(1, rng), std::logic_error);
  const float a[1] = {0};
  EXPECT_THROW(buffer.add_step(0, a, 0, false, r.obs(1, 0, 0), false), std::logic_error);
  const std::vector<float> wrong(3);
  EXPECT_THROW(buffer.begin_episode(0, {wrong, r.features, r.achieved}), std::invalid_argument);
  EXPECT_THROW(ReplayBuffer(r.layout, 10, 8), std::invalid_argument);
}

}  // namespace
}  // namespace hrlnav::learn
