#include "hrlnav/core/thread_pool.hpp"

#include <stdexcept>

namespace hrlnav {

bool DeferredJob::try_run() {
  int expected = kPending;
  if (!state_.compare_exchange_strong(expected, kRunning)) return false;
  try {
    fn_();
  } catch (...) {
    error_ = std::current_exception();
  }
  {
    const std::lock_guard lock(mutex_);
    state_ = kDone;
  }
  done_cv_.notify_all();
  return true;
}

void DeferredJob::run_or_wait() {
  if (!try_run()) {
    std::unique_lock lock(mutex_);
    done_cv_.wait(lock, [&] { return state_ == kDone || state_ == kCancelled; });
  }
  if (state_ == kCancelled) throw std::logic_error("DeferredJob: waited on a cancelled job");
  if (error_) std::rethrow_exception(error_);
}

void DeferredJob::cancel() {
  int expected = kPending;
  if (state_.compare_exchange_strong(expected, kCancelled)) return;
  std::unique_lock lock(mutex_);
  done_cv_.wait(lock, [&] { return state_ == kDone || state_ == kCancelled; });
}

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) throw std::invalid_argument("ThreadPool: threads must be >= 1");
  workers_.reserve(static_cast<std::size_t>(threads));
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { worker_main(); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_cv_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::parallel_for(int n, const std::function<void(int)>& body) {
  if (n <= 0) return;
  Loop loop;
  loop.body = &body;
  loop.n = n;
  std::unique_lock lock(mutex_);
  if (loop_ != nullptr) throw std::logic_error("ThreadPool::parallel_for: nested or concurrent call");
  loop_ = &loop;
  work_cv_.notify_all();
  loop_done_cv_.wait(lock, [&] { return loop.finished == loop.n; });
  loop_ = nullptr;
  lock.unlock();
  if (loop.error) std::rethrow_exception(loop.error);
}

void ThreadPool::submit_background(std::shared_ptr<DeferredJob> job) {
  {
    const std::lock_guard lock(mutex_);
    background_.push_back(std::move(job));
  }
  work_cv_.notify_one();
}

void ThreadPool::worker_main() {
  std::unique_lock lock(mutex_);
  for (;;) {
    work_cv_.wait(lock,
                  [&] { return stopping_ || (loop_ != nullptr && loop_->next < loop_->n) || !background_.empty(); });
    if (loop_ != nullptr && loop_->next < loop_->n) {  // urgent work first
      Loop* loop = loop_;
      const int i = loop->next++;
      lock.unlock();
      std::exception_ptr error;
      try {
        (*loop->body)(i);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      if (error && !loop->error) loop->error = error;
      if (++loop->finished == loop->n) loop_done_cv_.notify_all();
      continue;
    }
    if (!background_.empty()) {
      std::shared_ptr<DeferredJob> job = std::move(background_.front());
      background_.pop_front();
      lock.unlock();
      job->try_run();
      lock.lock();
      continue;
    }
    if (stopping_) return;
  }
}

}  // namespace hrlnav
