#pragma once
// Process-wide settings that decide how fast LibTorch runs on a CPU: its thread
// count and glibc's habit of returning large blocks to the kernel after every
// free (each SAC update allocates and frees tens of MB of activations; letting
// glibc keep them is a 3-4x speed-up here).
#include <chrono>
#include <string>
#include <vector>

#include <torch/types.h>

namespace hrlnav::learn {

/// OMP_NUM_THREADS where it is set to a whole number, else the hardware threads.
int default_thread_count();

/// Sets torch's intra-op threads (0: default_thread_count()) and the malloc
/// thresholds. Idempotent; call before the first tensor operation.
void configure_runtime(int threads = 0);

/// Chooses torch's intra-op thread count for a stream of equal work units (SAC
/// updates) by timing them. On an idle machine all cores win; where another
/// process holds a core, every parallel region waits for the OpenMP thread that
/// shares it, and fewer threads are faster (measured on 2 cores with one busy: 3.7
/// updates/s on 2 threads, 9.1 on 1, against 14.5 idle). Each probe round tries
/// every candidate (all threads, then halving down to 1) on a few units, after one
/// warm-up unit each, and keeps the fastest until reprobe(). Thread counts change
/// floating-point summation order: a run that must be bit-reproducible fixes its
/// threads instead.
class ThreadTuner {
 public:
  explicit ThreadTuner(int max_threads, int units_per_candidate = 3);

  /// Sets the thread count for the next unit; call before each one.
  void before_unit();
  /// Reports the unit's wall time (seconds); call after each one.
  void after_unit(double seconds);
  /// Probes again from the next unit (the machine's load may have changed).
  void reprobe();

  /// Runs one unit, `unit()`, on the thread count for it, timed: before_unit(),
  /// the call, after_unit(). Returns what `unit()` returns.
  template <typename Unit>
  decltype(auto) run(Unit&& unit) {
    before_unit();
    const auto start = std::chrono::steady_clock::now();
    decltype(auto) result = unit();
    after_unit(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return result;
  }

  bool probing() const noexcept { return probing_; }
  /// The thread count chosen by the last probe (all threads before any).
  int chosen() const noexcept { return chosen_; }

 private:
  std::vector<int> candidates_;
  std::vector<double> seconds_;
  int units_per_candidate_;
  bool probing_ = true;
  std::size_t candidate_ = 0;
  int unit_ = 0;  ///< within the current candidate; unit 0 is its warm-up
  int chosen_;
};

/// "cpu", "cuda" or "cuda:N". Throws std::invalid_argument naming the value if
/// it is malformed, or if CUDA is asked for but this LibTorch has none.
torch::Device parse_device(const std::string& name);

}  // namespace hrlnav::learn
