#pragma once
// Replay-buffer writes recorded in one process and replayed, in order, into the buffer
// of another: what a collector sends its learner in a distributed run. Scans travel as
// float16, which is how the buffer stores them, so a replayed log leaves the buffer
// exactly as the direct writes would have.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hrlnav/learn/replay_buffer.hpp"
#include "hrlnav/learn/transition_sink.hpp"

namespace hrlnav::learn {

class TransitionLog : public TransitionSink {
 public:
  explicit TransitionLog(ReplayLayout layout) : layout_(layout) {}

  void begin_episode(int stream, const ObservationView& first) override;
  void add_step(int stream, std::span<const float> action, float reward, bool terminal, const ObservationView& next,
                bool episode_over) override;

  /// Writes every recorded call into `buffer`, stream s as stream s + stream_offset.
  void replay_into(ReplayBuffer& buffer, int stream_offset) const;
  std::int64_t steps() const noexcept { return steps_; }
  /// One more than the highest stream recorded (0: none).
  int streams() const noexcept;
  void clear();

  std::vector<std::uint8_t> to_bytes() const;
  /// Throws InputError naming `source` and the field where the bytes are not a log of
  /// this layout (a collector of another run or version).
  static TransitionLog from_bytes(std::span<const std::uint8_t> bytes, ReplayLayout layout, const std::string& source);

 private:
  struct Call {
    std::int32_t stream = 0;
    std::uint8_t step = 0;  ///< 0: begin_episode, 1: add_step
    std::uint8_t terminal = 0;
    std::uint8_t over = 0;
    float reward = 0;
  };
  void record_observation(const ObservationView& obs);

  ReplayLayout layout_;
  std::vector<Call> calls_;
  std::vector<std::uint16_t> signal_;                // float16 bits, one row per call
  std::vector<float> features_, achieved_, action_;  // action: one row per add_step
  std::int64_t steps_ = 0;
};

}  // namespace hrlnav::learn
