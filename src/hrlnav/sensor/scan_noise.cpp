#include "hrlnav/sensor/scan_noise.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hrlnav {

std::optional<double> estimate_range_noise(std::span<const float> scan, double range, int min_triples) {
  const std::size_t n = scan.size();
  std::vector<double> second;
  second.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = scan[(i + n - 1) % n];
    const double b = scan[i];
    const double c = scan[(i + 1) % n];
    if (!(a < range && b < range && c < range)) continue;
    second.push_back(std::abs(a - 2.0 * b + c));
  }
  if (static_cast<int>(second.size()) < std::max(1, min_triples)) return std::nullopt;
  const auto mid = second.begin() + static_cast<std::ptrdiff_t>(second.size() / 2);
  std::nth_element(second.begin(), mid, second.end());
  // For a normal x, median |x| = 0.6745 sd; the second difference has sd sqrt(6) sigma.
  return *mid / (0.6744897501960817 * std::sqrt(6.0));
}

}  // namespace hrlnav
