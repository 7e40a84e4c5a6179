// The CI learning task trained by 2 MPI ranks (mpirun -n 2): rank 0 learns from both
// ranks' steps and must reach the success the single-process run must reach
// (tests/skills/learning_test.cpp: >= 0.9 on the same 50 episodes).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "hrlnav/distributed/distributed_training.hpp"
#include "hrlnav/skills/skill_trainer.hpp"
#include "support/learning_task.hpp"

namespace hrlnav {
namespace {

const MpiSession* g_mpi = nullptr;

TEST(MpiTraining, TwoRanksLearnTheCiLearningTask) {
  ASSERT_EQ(g_mpi->size(), 2) << "run under mpirun -n 2";
  const MpiCollectorLink link(*g_mpi);
  const auto out = std::filesystem::temp_directory_path() / "hrlnav_mpi_learning_test";
  if (g_mpi->root()) std::filesystem::remove_all(out);
  TrainOptions options;
  options.out = out;
  options.seed = 3;
  options.progress = false;
  options.link = &link;
  TrainingConfig config = testing::learning_task();
  config.threads = 1;  // two processes on two cores
  const TrainSummary summary = train_skills(config, testing::near_goal_room(), options);
  if (!g_mpi->root()) return;  // a collector: the learner checks
  EXPECT_EQ(summary.epochs_done, 14);
  std::printf("trained on 2 ranks in %.0f s: %.1f updates/s, %.0f env steps/s\n", summary.wall_time_s,
              summary.updates_per_s, summary.env_steps_per_s);
  const EvalSummary result = testing::evaluate_learning_task(out / "policy.pt");
  EXPECT_GE(result.success.value, 0.9) << "collisions " << result.collision.value << ", timeouts "
                                       << result.timeout.value;
  std::printf("evaluation: success %.2f, collisions %.2f\n", result.success.value, result.collision.value);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace hrlnav

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const hrlnav::MpiSession mpi;
  hrlnav::g_mpi = &mpi;
  // One report: the collector's copy of the test passes as soon as it has collected.
  if (!mpi.root()) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
