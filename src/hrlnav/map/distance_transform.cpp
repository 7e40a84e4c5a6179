#include "hrlnav/map/distance_transform.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hrlnav {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

/// 1-D squared distance transform of f (length n) into d, via the lower envelope of
/// parabolas. v and z are scratch of size n and n+1.
void transform_1d(const float* f, float* d, int n, int* v, double* z) {
  int k = 0;
  int first = 0;
  while (first < n && f[first] == kInf) ++first;
  if (first == n) {
    for (int q = 0; q < n; ++q) d[q] = kInf;
    return;
  }
  v[0] = first;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = first + 1; q < n; ++q) {
    if (f[q] == kInf) continue;
    const auto fq = static_cast<double>(f[q]);
    // z[0] = -inf, so the envelope never shrinks below one parabola.
    double s = 0.0;
    for (;;) {
      const int p = v[k];
      s = ((fq + static_cast<double>(q) * q) - (static_cast<double>(f[p]) + static_cast<double>(p) * p)) /
          (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = static_cast<float>(dq * dq + static_cast<double>(f[v[k]]));
  }
}

}  // namespace

std::vector<float> squared_distance_transform(int width, int height, std::span<const std::uint8_t> is_site) {
  if (width < 0 || height < 0 || is_site.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("distance_transform: mask size does not match width*height");
  }
  const auto w = static_cast<std::size_t>(width);
  std::vector<float> out(is_site.size());
  // Columns: exact 1-D distance to the nearest site in the column (two sweeps).
  for (std::size_t x = 0; x < w; ++x) {
    float run = kInf;
    for (int y = 0; y < height; ++y) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      run = is_site[i] != 0 ? 0.0F : run + 1.0F;
      out[i] = run;
    }
    run = kInf;
    for (int y = height - 1; y >= 0; --y) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      run = is_site[i] != 0 ? 0.0F : run + 1.0F;
      if (run < out[i]) out[i] = run;
    }
  }
  for (float& v : out) v = v == kInf ? kInf : v * v;
  // Rows: lower envelope of parabolas.
  std::vector<float> f(w);
  std::vector<int> v(w);
  std::vector<double> z(w + 1);
  for (int y = 0; y < height; ++y) {
    float* row = out.data() + static_cast<std::size_t>(y) * w;
    std::copy(row, row + w, f.begin());
    transform_1d(f.data(), row, width, v.data(), z.data());
  }
  return out;
}

std::vector<float> distance_transform(int width, int height, std::span<const std::uint8_t> is_site) {
  std::vector<float> d = squared_distance_transform(width, height, is_site);
  for (float& x : d) x = std::sqrt(x);
  return d;
}

std::vector<float> distance_to_obstacles(const OccupancyGrid& grid) {
  std::vector<std::uint8_t> obstacle(grid.cells().size());
  for (std::size_t i = 0; i < obstacle.size(); ++i) obstacle[i] = grid.cells()[i] == OccupancyGrid::kOccupied ? 1 : 0;
  return distance_transform(grid.width(), grid.height(), obstacle);
}

}  // namespace hrlnav
