#pragma once
// A fixed pool of worker threads with two kinds of work: urgent parallel loops
// (the caller waits for them) and background jobs that run whenever no urgent work
// is queued (e.g. preparing the next episode while the current ones step).
// OpenMP's parallel regions cannot leave work running past their end, hence our own.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace hrlnav {

/// A job that runs exactly once: on a pool worker, or on whoever needs its result first.
class DeferredJob {
 public:
  explicit DeferredJob(std::function<void()> fn) : fn_(std::move(fn)) {}
  /// Runs the job here if nobody has started it; returns false if it was already claimed.
  bool try_run();
  /// Makes sure the job has run (running it here if needed); rethrows its exception.
  void run_or_wait();
  /// Drops the job if it has not started; waits for it if it is running.
  void cancel();

 private:
  enum State { kPending, kRunning, kDone, kCancelled };
  std::function<void()> fn_;
  std::atomic<int> state_{kPending};
  std::mutex mutex_;
  std::condition_variable done_cv_;
  std::exception_ptr error_;
};

class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const noexcept { return static_cast<int>(workers_.size()); }

  /// Runs body(i) for i in [0, n) on the workers and waits; rethrows the first
  /// exception. Must not be called from a worker.
  void parallel_for(int n, const std::function<void(int)>& body);

  /// Queues a background job.
  void submit_background(std::shared_ptr<DeferredJob> job);

 private:
  struct Loop {
    const std::function<void(int)>* body = nullptr;
    int n = 0;
    int next = 0;      // guarded by mutex_
    int finished = 0;  // guarded by mutex_
    std::exception_ptr error;
  };
  void worker_main();

  std::mutex mutex_;
  std::condition_variable work_cv_;
  std::condition_variable loop_done_cv_;
  Loop* loop_ = nullptr;
  std::deque<std::shared_ptr<DeferredJob>> background_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace hrlnav
