#include "hrlnav/learn/runtime.hpp"

#include <malloc.h>

#include <stdexcept>
#include <thread>

#include <torch/cuda.h>
#include <torch/utils.h>

namespace hrlnav::learn {

void configure_runtime(int threads) {
  // Keep freed activations in the heap: the largest mmap threshold glibc accepts
  // on 64-bit (32 MiB) and a trim threshold far above a training step's peak.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
  if (threads <= 0) threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  // torch::get_num_threads() reports 1 on some VMs: set it explicitly.
  if (torch::get_num_threads() != threads) torch::set_num_threads(threads);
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
