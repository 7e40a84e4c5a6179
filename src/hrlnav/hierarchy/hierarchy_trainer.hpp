#pragma once
// Phase 2 (PAPER.md §5): SAC with hindsight goal relabelling learns the
// high-level policy that picks a skill vector every step; the frozen phase-1
// network (deterministic, batched over the environments, no gradients) drives.
// Sparse reward: 0 at the goal, -1 otherwise; a crash does not end the episode
// (the robot is put back where it was). Outputs as phase 1 (skill_trainer.hpp).
#include <filesystem>

#include "hrlnav/skills/skill_trainer.hpp"

namespace hrlnav {

/// Trains (or resumes) on `scenario` on top of the skill family in `low_policy`.
/// A resumed run must use the same low level (checked by fingerprint).
TrainSummary train_hierarchy(const TrainingConfig& config, const Scenario& scenario,
                             const std::filesystem::path& low_policy, const TrainOptions& options);

}  // namespace hrlnav
