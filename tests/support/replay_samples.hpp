#pragma once
// Two replay buffers that hold the same transitions draw the same batches from the
// same seed: the check that a buffer written another way (saved and loaded, replayed
// from a transition log) is the same buffer.
#include <gtest/gtest.h>

#include <torch/torch.h>

#include "hrlnav/core/random.hpp"
#include "hrlnav/learn/replay_buffer.hpp"

namespace hrlnav::testing {

inline void expect_same_samples(const learn::ReplayBuffer& a, const learn::ReplayBuffer& b) {
  ASSERT_EQ(a.transitions(), b.transitions());
  Rng ra(9), rb(9);
  const learn::TransitionBatch x = a.sample(64, ra), y = b.sample(64, rb);
  EXPECT_TRUE(torch::equal(x.signal, y.signal));
  EXPECT_TRUE(torch::equal(x.next_signal, y.next_signal));
  EXPECT_TRUE(torch::equal(x.features, y.features));
  EXPECT_TRUE(torch::equal(x.next_features, y.next_features));
  EXPECT_TRUE(torch::equal(x.action, y.action));
  EXPECT_TRUE(torch::equal(x.reward, y.reward));
  EXPECT_TRUE(torch::equal(x.terminal, y.terminal));
}

}  // namespace hrlnav::testing
