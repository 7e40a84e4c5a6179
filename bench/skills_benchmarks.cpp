#include "skills_benchmarks.hpp"

#include <benchmark/benchmark.h>

#include "hrlnav/skills/skill_relabelling.hpp"
#include "learn_benchmarks.hpp"

namespace hrlnav::bench {

namespace {

void replay_sample_her_batch256(benchmark::State& state) {
  const learn::ReplayBuffer buffer = random_replay_buffer(kSkillAchievedDim);
  const learn::GoalRelabelling her = skill_relabelling(0.5, ObservationEncoding{}, {15.0, 50.0, 0.5});
  Rng rng(4);
  for (auto _ : state) benchmark::DoNotOptimize(buffer.sample(256, rng, &her));
  state.SetItemsProcessed(state.iterations());
}

/// One phase-1 update as the training loop runs it with `her_ratio: 0.5`: the batch
/// sampled and relabelled, then the bfloat16-encoder update; beside
/// learn/sac_update_bf16 it prices what relabelling adds to an update.
void sac_update_her_bf16(benchmark::State& state) {
  const learn::GoalRelabelling her = skill_relabelling(0.5, ObservationEncoding{}, {15.0, 50.0, 0.5});
  learn::SacConfig config;
  config.encoder_precision = learn::Precision::bfloat16;
  time_sac_updates(state, random_replay_buffer(kSkillAchievedDim), config, &her);
}

}  // namespace

void register_skills_benchmarks() {
  benchmark::RegisterBenchmark("skills/replay_sample_her_batch256", replay_sample_her_batch256)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("skills/sac_update_her_bf16", sac_update_her_bf16)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace hrlnav::bench
