#include "hrlnav/learn/runtime.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

#include <torch/torch.h>

namespace hrlnav::learn {
namespace {

/// Feeds the tuner one probe round: `unit_seconds(threads)` per unit, the warm-up
/// units 10 s (never the ones compared). Returns the thread counts it set.
template <typename Seconds>
std::vector<int> probe(ThreadTuner& tuner, const Seconds& unit_seconds) {
  std::vector<int> used;
  int warm_up_of = -1;
  while (tuner.probing()) {
    tuner.before_unit();
    const int t = torch::get_num_threads();
    used.push_back(t);
    tuner.after_unit(t != warm_up_of ? 10.0 : unit_seconds(t));
    warm_up_of = t;
  }
  return used;
}

TEST(ThreadTuner, KeepsTheFastestThreadCountAndProbesAgainOnRequest) {
  const int before = torch::get_num_threads();
  ThreadTuner tuner(4, 2);
  // Candidates 4, 2, 1; each a warm-up unit and two measured ones.
  const std::vector<int> used = probe(tuner, [](int t) { return t == 2 ? 1.0 : 3.0; });
  EXPECT_EQ(used, (std::vector<int>{4, 4, 4, 2, 2, 2, 1, 1, 1}));
  EXPECT_EQ(tuner.chosen(), 2);
  tuner.before_unit();
  EXPECT_EQ(torch::get_num_threads(), 2) << "after the probe every unit runs on the choice";
  tuner.after_unit(100.0);
  EXPECT_EQ(tuner.chosen(), 2) << "slow units after the probe change nothing until reprobe()";
  // The machine got busy: one thread is now the fastest.
  tuner.reprobe();
  (void)probe(tuner, [](int t) { return t == 1 ? 1.0 : 5.0; });
  EXPECT_EQ(tuner.chosen(), 1);
  ThreadTuner single(1);
  EXPECT_FALSE(single.probing()) << "nothing to choose on one core";
  torch::set_num_threads(before);
}

TEST(Runtime, TheThreadCountFollowsOmpNumThreadsWhenItIsAWholeNumber) {
  const char* before = std::getenv("OMP_NUM_THREADS");
  const std::string saved = before != nullptr ? before : "";
  const int cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  ::setenv("OMP_NUM_THREADS", "3", 1);
  EXPECT_EQ(default_thread_count(), 3);
  for (const char* bad : {"", "two", "0", "-1", "4x"}) {
    ::setenv("OMP_NUM_THREADS", bad, 1);
    EXPECT_EQ(default_thread_count(), cores) << "'" << bad << "'";
  }
  ::unsetenv("OMP_NUM_THREADS");
  EXPECT_EQ(default_thread_count(), cores);
  if (before != nullptr) ::setenv("OMP_NUM_THREADS", saved.c_str(), 1);
}

}  // namespace
}  // namespace hrlnav::learn
