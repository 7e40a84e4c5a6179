#pragma once
// Benchmarks of the learning core: one SAC update of the paper network (batch
// 256), the actor's batch-1 forward pass (a control step) and replay sampling.

namespace hrlnav::bench {

/// Registers: learn/sac_update, learn/actor_forward_batch1, learn/replay_sample_batch256.
void register_learn_benchmarks();

}  // namespace hrlnav::bench
