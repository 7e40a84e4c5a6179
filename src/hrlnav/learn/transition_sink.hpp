#pragma once
// Where a training loop's environment steps go: the replay buffer itself, or a log of
// the same writes that another process replays into its buffer (TransitionLog).
#include <span>

namespace hrlnav::learn {

struct ObservationView;

class TransitionSink {
 public:
  virtual ~TransitionSink() = default;
  /// Starts an episode in `stream` with its first observation (closing one still open).
  virtual void begin_episode(int stream, const ObservationView& first) = 0;
  /// The step from the stream's latest observation: action, reward, whether the next
  /// state is terminal, the next observation; `episode_over` closes the episode.
  virtual void add_step(int stream, std::span<const float> action, float reward, bool terminal,
                        const ObservationView& next, bool episode_over) = 0;
};

}  // namespace hrlnav::learn
