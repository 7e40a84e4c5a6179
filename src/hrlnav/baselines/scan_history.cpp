#include "hrlnav/baselines/scan_history.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hrlnav {

ScanHistory::ScanHistory(int frames, int rays) : frames_(frames), rays_(rays) {
  if (frames < 1 || rays < 1) throw std::invalid_argument("ScanHistory: frames and rays must be at least 1");
  ring_.assign(static_cast<std::size_t>(frames) * static_cast<std::size_t>(rays), 0.0F);
}

void ScanHistory::check(std::span<const float> scan) const {
  if (scan.size() != static_cast<std::size_t>(rays_)) {
    throw std::invalid_argument("ScanHistory: a scan of " + std::to_string(scan.size()) + " rays, expected " +
                                std::to_string(rays_));
  }
}

void ScanHistory::reset(std::span<const float> scan) {
  check(scan);
  for (int f = 0; f < frames_; ++f) std::copy(scan.begin(), scan.end(), ring_.begin() + f * rays_);
  newest_ = frames_ - 1;
}

void ScanHistory::push(std::span<const float> scan) {
  check(scan);
  newest_ = (newest_ + 1) % frames_;
  std::copy(scan.begin(), scan.end(), ring_.begin() + newest_ * rays_);
}

void ScanHistory::write(std::span<float> out) const {
  if (out.size() != ring_.size()) throw std::invalid_argument("ScanHistory::write: wrong output size");
  for (int f = 0; f < frames_; ++f) {
    const int slot = (newest_ + 1 + f) % frames_;  // oldest first
    std::copy_n(ring_.begin() + slot * rays_, rays_, out.begin() + f * rays_);
  }
}

}  // namespace hrlnav
