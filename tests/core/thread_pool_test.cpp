#include "hrlnav/core/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace hrlnav {
namespace {

TEST(ThreadPool, ParallelForRunsEveryIndexOnce) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    std::vector<std::atomic<int>> hits(1000);
    pool.parallel_for(1000, [&](int i) { hits[static_cast<std::size_t>(i)]++; });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
  }
}

TEST(ThreadPool, ParallelForRethrowsAndStaysUsable) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.parallel_for(10,
                                 [](int i) {
                                   if (i == 3) throw std::runtime_error("boom");
                                 }),
               std::runtime_error);
  std::atomic<int> n{0};
  pool.parallel_for(5, [&](int) { ++n; });
  EXPECT_EQ(n.load(), 5);
}

TEST(ThreadPool, BackgroundJobRunsOnceEvenIfAlsoNeededInline) {
  ThreadPool pool(1);
  std::atomic<int> runs{0};
  auto job = std::make_shared<DeferredJob>([&] { ++runs; });
  pool.submit_background(job);
  job->run_or_wait();
  job->run_or_wait();
  EXPECT_EQ(runs.load(), 1);
}

TEST(ThreadPool, WaitingOnABackgroundJobFromTheOnlyWorkerDoesNotDeadlock) {
  ThreadPool pool(1);
  std::atomic<int> runs{0};
  auto job = std::make_shared<DeferredJob>([&] { ++runs; });
  pool.parallel_for(1, [&](int) {
    pool.submit_background(job);  // queued behind us on the only worker
    job->run_or_wait();           // so we run it ourselves
  });
  EXPECT_EQ(runs.load(), 1);
}

TEST(ThreadPool, JobExceptionReachesTheWaiter) {
  ThreadPool pool(1);
  auto job = std::make_shared<DeferredJob>([] { throw std::runtime_error("reset failed"); });
  EXPECT_THROW(job->run_or_wait(), std::runtime_error);
}

TEST(ThreadPool, CancelledJobNeverRuns) {
  std::atomic<int> runs{0};
  auto job = std::make_shared<DeferredJob>([&] { ++runs; });
  job->cancel();
  EXPECT_FALSE(job->try_run());
  EXPECT_EQ(runs.load(), 0);
}

}  // namespace
}  // namespace hrlnav
