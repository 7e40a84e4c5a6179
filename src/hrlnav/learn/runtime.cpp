#include "hrlnav/learn/runtime.hpp"

#include <malloc.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include <torch/cuda.h>
#include <torch/utils.h>

namespace hrlnav::learn {

int default_thread_count() {
  // The user's OpenMP setting wins over the core count, as it does for PyTorch.
  if (const char* omp = std::getenv("OMP_NUM_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(omp, &end, 10);
    if (end != omp && *end == '\0' && n >= 1 && n <= 4096) return static_cast<int>(n);
  }
  return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

void configure_runtime(int threads) {
  // Keep freed activations in the heap: the largest mmap threshold glibc accepts
  // on 64-bit (32 MiB) and a trim threshold far above a training step's peak.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
  if (threads <= 0) threads = default_thread_count();
  // torch::get_num_threads() reports 1 on some VMs: set it explicitly.
  if (torch::get_num_threads() != threads) torch::set_num_threads(threads);
}

ThreadTuner::ThreadTuner(int max_threads, int units_per_candidate)
    : units_per_candidate_(std::max(1, units_per_candidate)), chosen_(std::max(1, max_threads)) {
  for (int t = chosen_; t > 1; t /= 2) candidates_.push_back(t);
  candidates_.push_back(1);
  seconds_.assign(candidates_.size(), 0.0);
  probing_ = candidates_.size() > 1;
}

void ThreadTuner::reprobe() {
  probing_ = candidates_.size() > 1;
  candidate_ = 0;
  unit_ = 0;
  std::fill(seconds_.begin(), seconds_.end(), 0.0);
}

void ThreadTuner::before_unit() {
  const int want = probing_ ? candidates_[candidate_] : chosen_;
  if (torch::get_num_threads() != want) torch::set_num_threads(want);
}

void ThreadTuner::after_unit(double seconds) {
  if (!probing_) return;
  if (unit_ > 0) seconds_[candidate_] += seconds;  // the units after the warm-up
  if (++unit_ <= units_per_candidate_) return;
  unit_ = 0;
  if (++candidate_ < candidates_.size()) return;
  const auto fastest = std::min_element(seconds_.begin(), seconds_.end());  // equal unit counts: least total
  chosen_ = candidates_[static_cast<std::size_t>(fastest - seconds_.begin())];
  probing_ = false;
}

torch::Device parse_device(const std::string& name) {
  if (name == "cpu") return torch::kCPU;
  if (name == "cuda" || name.rfind("cuda:", 0) == 0) {
    if (!torch::cuda::is_available()) {
      throw std::invalid_argument("device '" + name + "': this LibTorch build has no usable CUDA device");
    }
    try {
      return torch::Device(name);
    } catch (const c10::Error&) {
      throw std::invalid_argument("device '" + name + "': expected cpu, cuda or cuda:N");
    }
  }
  throw std::invalid_argument("device '" + name + "': expected cpu, cuda or cuda:N");
}

}  // namespace hrlnav::learn
