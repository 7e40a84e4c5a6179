#pragma once
// Process-wide settings that decide how fast LibTorch runs on a CPU: its thread
// count and glibc's habit of returning large blocks to the kernel after every
// free (each SAC update allocates and frees tens of MB of activations; letting
// glibc keep them is a 3-4x speed-up here).
#include <string>

#include <torch/types.h>

namespace hrlnav::learn {

/// Sets torch's intra-op threads (0: all hardware threads) and the malloc
/// thresholds. Idempotent; call before the first tensor operation.
void configure_runtime(int threads = 0);

/// "cpu", "cuda" or "cuda:N". Throws std::invalid_argument naming the value if
/// it is malformed, or if CUDA is asked for but this LibTorch has none.
torch::Device parse_device(const std::string& name);

}  // namespace hrlnav::learn
