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

}  // namespace

void register_skills_benchmarks() {
  benchmark::RegisterBenchmark("skills/replay_sample_her_batch256", replay_sample_her_batch256)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
}

}  // namespace hrlnav::bench
