#pragma once
// Experience replay for off-policy learning, sized for millions of transitions:
// every observation is stored once (a transition's next observation is the next
// row of its stream), signals are stored as float16, and goal relabelling
// (HER, "future" strategy) happens at sampling time in the same buffer.
//
// The buffer is split into one ring per stream (one per parallel environment);
// episodes are contiguous rows within a stream.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <vector>

#include <torch/types.h>

#include "hrlnav/core/random.hpp"
#include "hrlnav/learn/transition_sink.hpp"

namespace hrlnav::learn {

struct ReplayLayout {
  int signal_length = 512;
  int feature_dim = 9;
  int action_dim = 2;
  /// Per-observation "achieved goal" (e.g. the robot's x, y, heading), used only
  /// for relabelling; 0 when the task has no goals.
  int achieved_dim = 0;
};

/// One observation as the buffer sees it.
struct ObservationView {
  std::span<const float> signal;
  std::span<const float> features;
  std::span<const float> achieved;  ///< empty when achieved_dim == 0
};

/// A sampled batch (CPU tensors, float32). terminal is 1 where the next state is
/// terminal (no bootstrapping).
struct TransitionBatch {
  torch::Tensor signal, features, action, reward, terminal, next_signal, next_features;
  torch::Tensor relabelled;  ///< [B] bool: the goal was replaced
  /// [B] the discount of each sample's bootstrap (gamma^k for k steps); undefined for
  /// one-step samples, whose discount is the learner's gamma.
  torch::Tensor discount;
  TransitionBatch to(torch::Device device) const;
};

/// Multi-step targets: a sample's reward is the discounted sum of up to `steps`
/// rewards of its episode (fewer where the episode ends first) and its next state
/// the one after them. Goal-relabelled samples stay one-step (their rewards change
/// with the new goal).
struct MultiStep {
  int steps = 1;
  double gamma = 0.99;
};

/// n transitions whose goal is being replaced, as the task's reward hook sees them.
struct RelabelledTransitions {
  torch::Tensor features, next_features;  ///< [n, D] as stored, i.e. for the original goal
  torch::Tensor achieved, next_achieved;  ///< [n, A]
  torch::Tensor reward, terminal;         ///< [n] as stored
  torch::Tensor goal;                     ///< [n, G] the new goal
};

/// What goal relabelling needs from the task, vectorised over n transitions.
struct GoalRelabelling {
  double ratio = 0.8;  ///< share of sampled transitions whose goal is relabelled
  int goal_dim = 2;    ///< the goal is the first goal_dim entries of an achieved vector
  /// features [n, D] of observations taken at `achieved` [n, A], rewritten for a
  /// new goal [n, G] (returns the new features).
  std::function<torch::Tensor(const torch::Tensor& features, const torch::Tensor& achieved, const torch::Tensor& goal)>
      relabel_features;
  /// Reward [n] and terminal [n] of the transitions under their new goal (the
  /// stored reward lets a task keep the terms that do not depend on the goal).
  std::function<std::pair<torch::Tensor, torch::Tensor>(const RelabelledTransitions&)> reward;
};

class ReplayBuffer : public TransitionSink {
 public:
  /// `capacity` observations in all, split evenly over `streams`.
  ReplayBuffer(ReplayLayout layout, std::int64_t capacity, int streams);

  /// Starts an episode in `stream` with its first observation. An episode still
  /// open in that stream is closed (its last row keeps no transition).
  void begin_episode(int stream, const ObservationView& first) override;
  /// Records the step from the stream's latest observation: the action taken, the
  /// reward, whether the next state is terminal, and the next observation.
  /// `episode_over` closes the episode (terminal or truncated).
  void add_step(int stream, std::span<const float> action, float reward, bool terminal, const ObservationView& next,
                bool episode_over) override;

  /// Uniform over stored transitions; with `her`, ratio of them get a goal
  /// achieved later in the same episode ("future" strategy), with features,
  /// reward and terminal recomputed by the task.
  TransitionBatch sample(int batch_size, Rng& rng, const GoalRelabelling* her = nullptr,
                         const MultiStep& multi_step = {}) const;

  std::int64_t transitions() const noexcept;  ///< sampleable transitions stored
  std::int64_t capacity() const noexcept { return rows_per_stream_ * streams(); }
  int streams() const noexcept { return static_cast<int>(streams_.size()); }
  const ReplayLayout& layout() const noexcept { return layout_; }
  /// Bytes held per observation row (the scan in float16 dominates).
  std::size_t bytes_per_row() const noexcept;

  /// Binary snapshot, written atomically; load() checks magic, version, layout
  /// and sizes and throws InputError naming the file and field.
  void save(const std::filesystem::path& path) const;
  void load(const std::filesystem::path& path);

 private:
  struct Stream {
    std::int64_t head = 0;            ///< next row to write (ring index = head % rows)
    std::int64_t written = 0;         ///< rows written in all
    std::int64_t episode_start = -1;  ///< absolute row of the open episode's first obs, -1 if none
    std::int64_t transitions = 0;     ///< rows with a transition currently in the ring
  };
  std::int64_t row_index(int stream, std::int64_t absolute) const noexcept;
  void write_observation(int stream, const ObservationView& obs);
  void close_episode(int stream);
  void gather(std::int64_t row, std::int64_t next_row, std::int64_t b, TransitionBatch& out) const;

  ReplayLayout layout_;
  std::int64_t rows_per_stream_;
  std::vector<Stream> streams_;
  // Row-major arrays, capacity rows each.
  std::vector<std::uint16_t> signal_;  // float16 bits
  std::vector<float> features_, achieved_, action_, reward_;
  std::vector<std::uint8_t> terminal_, has_transition_;
  std::vector<std::int64_t> episode_last_;  // absolute row of the episode's last obs; -1 while open
};

}  // namespace hrlnav::learn
