#pragma once
// The last few scans of one robot as one multi-channel signal: LONG (Long et al. 2018)
// sees 3 consecutive scans, from which its network can read how obstacles move.
#include <span>
#include <vector>

namespace hrlnav {

class ScanHistory {
 public:
  /// Throws std::invalid_argument unless frames >= 1 and rays >= 1.
  ScanHistory(int frames, int rays);

  /// An episode's first scan: the history holds it `frames` times (nothing older exists).
  void reset(std::span<const float> scan);
  /// The newest scan; the oldest drops out.
  void push(std::span<const float> scan);
  /// frames * rays values, oldest scan first (channel after channel).
  void write(std::span<float> out) const;

  int frames() const noexcept { return frames_; }
  int rays() const noexcept { return rays_; }

 private:
  void check(std::span<const float> scan) const;
  int frames_;
  int rays_;
  std::vector<float> ring_;  ///< frames x rays
  int newest_ = 0;           ///< the ring slot of the newest scan
};

}  // namespace hrlnav
