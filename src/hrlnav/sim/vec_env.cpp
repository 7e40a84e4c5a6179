#include "hrlnav/sim/vec_env.hpp"

#include <exception>
#include <mutex>
#include <stdexcept>

#include "hrlnav/core/random.hpp"

namespace hrlnav {

namespace {

/// Runs body(i) for i in [0, n) on `threads` OpenMP threads; the first exception
/// thrown by any iteration is rethrown on the caller's thread.
template <typename Body>
void parallel_for(int n, int threads, const Body& body) {
  std::exception_ptr error;
  std::mutex error_mutex;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int i = 0; i < n; ++i) {
    try {
      body(i);
    } catch (...) {
      const std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace

VecEnv::VecEnv(const NavEnv& prototype, int count, int threads) {
  if (count < 1) throw std::invalid_argument("VecEnv: count must be >= 1");
  set_threads(threads);
  envs_.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) envs_.emplace_back(prototype);
  episode_.assign(static_cast<std::size_t>(count), 0);
  final_observations_.resize(static_cast<std::size_t>(count));
}

void VecEnv::set_threads(int threads) {
  if (threads < 1) throw std::invalid_argument("VecEnv: threads must be >= 1");
  threads_ = threads;
}

std::vector<Observation> VecEnv::reset(std::uint64_t seed) {
  seed_ = seed;
  std::vector<Observation> obs(envs_.size());
  parallel_for(size(), threads_, [&](int i) {
    const auto k = static_cast<std::size_t>(i);
    episode_[k] = 1;
    obs[k] = envs_[k].reset(derive_seed(seed_, k, 0));
  });
  return obs;
}

std::vector<StepResult> VecEnv::step(std::span<const Twist> actions) {
  if (actions.size() != envs_.size()) throw std::invalid_argument("VecEnv::step: one action per environment needed");
  std::vector<StepResult> results(envs_.size());
  parallel_for(size(), threads_, [&](int i) {
    const auto k = static_cast<std::size_t>(i);
    results[k] = envs_[k].step(actions[k]);
    if (auto_reset && (results[k].terminated || results[k].truncated)) {
      final_observations_[k] = std::move(results[k].observation);
      results[k].observation = envs_[k].reset(derive_seed(seed_, k, episode_[k]++));
    }
  });
  return results;
}

}  // namespace hrlnav
