#pragma once
// How noisy a LiDAR's ranges are, read off one scan: along a smooth surface the
// second difference of neighbouring rays is noise alone (variance 6 sigma^2), and its
// median ignores the edges and corners. A safety layer can then keep a margin that
// grows with the noise instead of one sized for the worst sensor.
#include <optional>
#include <span>

namespace hrlnav {

/// The standard deviation of the range noise in `scan`, from the rays nearer than
/// `range` (m) whose neighbours are too; nullopt with fewer than `min_triples` of them.
std::optional<double> estimate_range_noise(std::span<const float> scan, double range, int min_triples = 32);

}  // namespace hrlnav
