#pragma once
// Benchmarks of phase 1's additions to the learning core: replay sampling with
// hindsight relabelling of skill rewards.

namespace hrlnav::bench {

/// Registers: skills/replay_sample_her_batch256 (half the goals relabelled, as
/// when a preset sets her_ratio: 0.5).
void register_skills_benchmarks();

}  // namespace hrlnav::bench
