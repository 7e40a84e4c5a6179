#pragma once
// Benchmarks of the learning core: one SAC update of the paper network (batch
// 256), the actor's batch-1 forward pass (a control step) and replay sampling.

#include <benchmark/benchmark.h>

#include "hrlnav/learn/replay_buffer.hpp"
#include "hrlnav/learn/sac.hpp"

namespace hrlnav::bench {

/// 20k random transitions of the paper's observation shape (512 rays, 9
/// features) in 8 streams, episodes of 200 steps; `achieved_dim` random
/// achieved-goal values per observation.
learn::ReplayBuffer random_replay_buffer(int achieved_dim);

/// Times SAC updates of the paper network (batch 256) on batches sampled from `buffer`,
/// relabelled by `her` where given, after three warm-up updates.
void time_sac_updates(benchmark::State& state, const learn::ReplayBuffer& buffer, const learn::SacConfig& config,
                      const learn::GoalRelabelling* her = nullptr);

/// Registers: learn/sac_update, learn/actor_forward_batch1, learn/replay_sample_batch256.
void register_learn_benchmarks();

}  // namespace hrlnav::bench
