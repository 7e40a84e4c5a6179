#pragma once
// The off-policy training loop both phases share (PAPER.md §4, §5): parallel
// environments collect steps with the current policy (uniform random actions
// during warm-up), then SAC updates from the replay buffer; per epoch a
// checkpoint, the deployable policy, metrics, curves and (sometimes) an
// evaluation. What differs between the phases is a TrainingTask.
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <torch/types.h>
#include <nlohmann/json.hpp>

#include "hrlnav/agents/agent.hpp"
#include "hrlnav/learn/replay_buffer.hpp"
#include "hrlnav/scenario/scenario.hpp"
#include "hrlnav/skills/observation_encoding.hpp"
#include "hrlnav/skills/skill_trainer.hpp"

namespace hrlnav {

/// What a phase adds to the loop: its features, actions, rewards and agent.
class TrainingTask {
 public:
  virtual ~TrainingTask() = default;
  virtual std::string phase() const = 0;  ///< "low" or "high": names the progress line
  /// The observation normalisation (the loop encodes the scan with it).
  virtual const ObservationEncoding& encoding() const = 0;
  virtual int feature_dim() const = 0;
  virtual int action_dim() const = 0;
  /// Per-observation achieved goal stored for relabelling (0: none).
  virtual int achieved_dim() const { return 0; }
  /// Environment i starts an episode (e.g. draws its skill vector).
  virtual void begin_episode(int env, Rng& rng) = 0;
  /// What begin_episode decided for environment i's open episode, saved with a
  /// checkpoint so that a resumed run continues the episode exactly (null: nothing).
  virtual nlohmann::json episode_state(int /*env*/) const { return nullptr; }
  virtual void restore_episode_state(int /*env*/, const nlohmann::json& /*state*/, const std::string& /*source*/) {}
  /// Writes environment i's features (and achieved goal) for an observation taken at
  /// `pose`: called once for each of the episode's observations, in order (a resumed
  /// run calls it again for the observation it stopped at), so a task may remember them.
  virtual void encode(int env, const Observation& obs, const Pose2& pose, std::span<float> features,
                      std::span<float> achieved) = 0;
  /// Robot commands from the policy's actions [N, A] in [-1, 1], given the batch's inputs.
  virtual std::vector<Twist> commands(const torch::Tensor& actions, const torch::Tensor& signal,
                                      const torch::Tensor& features) = 0;
  /// Called once per step, in order: a task may keep per-episode state for it.
  virtual double reward(int env, const StepResult& step) = 0;
  /// Whether the step ends the task (no bootstrapping); truncation is never terminal.
  virtual bool terminal(const StepResult& step) const { return step.terminated; }
  virtual const learn::GoalRelabelling* relabelling() const { return nullptr; }
  /// Saved with the weights; the deployable agent reads it back.
  virtual nlohmann::json policy_info() const = 0;
  /// The agent evaluated during training, driving with the policy file.
  virtual std::unique_ptr<Agent> evaluation_agent(const std::filesystem::path& policy_file) const = 0;
};

/// The policy's low-level actions [N, 2] in [-1, 1] as robot commands, row by row
/// through `encoding` (what both phases' commands() end with).
std::vector<Twist> twists_from_actions(const ObservationEncoding& encoding, const torch::Tensor& actions);

/// The torch runtime set up (`threads` as a config's) and the output folder made, before
/// a trainer builds anything else; the device options.device names.
torch::Device prepare_training_runtime(int threads, const TrainOptions& options);

/// Trains or resumes; `scenario.env` must already be configured for the phase.
TrainSummary run_training(TrainingTask& task, const TrainingConfig& config, const Scenario& scenario,
                          const TrainOptions& options);

}  // namespace hrlnav
