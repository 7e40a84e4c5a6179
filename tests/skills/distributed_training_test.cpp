// The learner/collector protocol of a distributed run (collector_link.hpp), with the
// processes as threads over an in-process link; tests/distributed/mpi_train.sh runs
// the same over MPI.
#include <gtest/gtest.h>

#include <filesystem>
#include <future>
#include <string>

#include "hrlnav/core/error.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/skills/skill_trainer.hpp"
#include "support/thread_link.hpp"
#include "support/training_fixtures.hpp"

namespace hrlnav {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("hrlnav_distributed_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

struct Outcome {
  TrainSummary learner;
  std::string fingerprint;
};

/// Rank 0 learns into `out`; rank 1 collects (with `collector_config`, the same by default).
Outcome train_on_two_ranks(const TrainingConfig& config, const std::filesystem::path& out, bool resume = false,
                           const TrainingConfig* collector_config = nullptr, const std::atomic<bool>* stop = nullptr) {
  const testing::ThreadLinks links(2);
  TrainOptions learner;
  learner.out = out;
  learner.seed = 5;
  learner.progress = false;
  learner.resume = resume;
  learner.stop = stop;
  learner.link = &links.rank(0);
  TrainOptions collector = learner;
  collector.out = out.string() + "_collector";
  collector.link = &links.rank(1);
  collector.stop = nullptr;
  const TrainingConfig& theirs = collector_config != nullptr ? *collector_config : config;
  auto collecting =
      std::async(std::launch::async, [&] { return train_skills(theirs, testing::small_room(), collector); });
  Outcome o;
  try {
    o.learner = train_skills(config, testing::small_room(), learner);
  } catch (...) {
    (void)collecting.wait_for(std::chrono::seconds(60));
    throw;
  }
  (void)collecting.get();
  EXPECT_FALSE(std::filesystem::exists(collector.out)) << "a collector writes nothing";
  if (!o.learner.interrupted) o.fingerprint = learn::Policy::load(out / "policy.pt").fingerprint();
  return o;
}

TEST(DistributedTraining, TwoProcessesCollectAnEpochsStepsForOneLearnerReproducibly) {
  TrainingConfig c = testing::tiny_training(3);
  c.save_replay = true;
  const auto out = fresh_dir("two");
  const Outcome first = train_on_two_ranks(c, out);
  EXPECT_EQ(first.learner.epochs_done, 3);
  // 30 rounds of 2 environments an epoch, split over 2 processes: 15 rounds each.
  EXPECT_EQ(first.learner.env_steps, 3 * 60);
  EXPECT_EQ(first.learner.replay_transitions, 3 * 60) << "every process's steps are in the learner's buffer";
  EXPECT_EQ(first.learner.updates, 3 * 5);
  const Outcome again = train_on_two_ranks(c, fresh_dir("two_again"));
  EXPECT_EQ(again.fingerprint, first.fingerprint) << "a fixed seed and number of processes: the same run";
  std::filesystem::remove_all(out);
  std::filesystem::remove_all(fresh_dir("two_again"));
}

TEST(DistributedTraining, AStoppedRunResumesWithItsBufferAndIsRefusedToAnotherNumberOfProcesses) {
  TrainingConfig c = testing::tiny_training(3);
  c.save_replay = true;
  const auto out = fresh_dir("stopped");
  const std::atomic<bool> stop{true};  // the first epoch's collection completes, its updates do not
  const Outcome stopped = train_on_two_ranks(c, out, false, nullptr, &stop);
  ASSERT_TRUE(stopped.learner.interrupted);
  EXPECT_EQ(stopped.learner.env_steps, 60);
  EXPECT_EQ(stopped.learner.updates, 0);

  TrainOptions alone;
  alone.out = out;
  alone.resume = true;
  alone.progress = false;
  try {
    (void)train_skills(c, testing::small_room(), alone);
    ADD_FAILURE() << "resumed by one process";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "state.ranks") << e.what();
  }

  const Outcome resumed = train_on_two_ranks(c, out, true);
  EXPECT_EQ(resumed.learner.epochs_done, 3);
  EXPECT_EQ(resumed.learner.env_steps, 3 * 60) << "the stopped epoch's steps are not collected twice";
  EXPECT_EQ(resumed.learner.replay_transitions, 3 * 60);
  std::filesystem::remove_all(out);
}

TEST(DistributedTraining, ACollectorOfAnotherConfigEndsTheRunNamingIt) {
  TrainingConfig c = testing::tiny_training(2);
  TrainingConfig other = c;
  other.envs = 3;
  try {
    (void)train_on_two_ranks(c, fresh_dir("mismatch"), false, &other);
    ADD_FAILURE() << "trained with a collector of another config";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "collector rank 1");
    EXPECT_EQ(e.field(), "env.envs") << e.what();
  }
  std::filesystem::remove_all(fresh_dir("mismatch"));
}

}  // namespace
}  // namespace hrlnav
