#include "hrlnav/core/random.hpp"

#include <cmath>

namespace hrlnav {

namespace {
__extension__ using Uint128 = unsigned __int128;  // GCC/Clang extension, for Lemire's method
}  // namespace

std::int64_t Rng::uniform_int(std::int64_t lo, std::int64_t hi) noexcept {
  if (hi <= lo) return lo;
  const std::uint64_t range = static_cast<std::uint64_t>(hi - lo) + 1U;
  if (range == 0) return static_cast<std::int64_t>((*this)());  // full 64-bit range
  // Lemire's nearly divisionless method.
  Uint128 m = static_cast<Uint128>((*this)()) * range;
  auto low = static_cast<std::uint64_t>(m);
  if (low < range) {
    const std::uint64_t threshold = (0 - range) % range;
    while (low < threshold) {
      m = static_cast<Uint128>((*this)()) * range;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return lo + static_cast<std::int64_t>(m >> 64U);
}

double Rng::normal() noexcept {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

Rng::State Rng::state() const noexcept {
  return State{{state_[0], state_[1], state_[2], state_[3]}, has_spare_, spare_};
}

void Rng::set_state(const State& s) noexcept {
  for (int i = 0; i < 4; ++i) state_[i] = s.words[i];
  has_spare_ = s.has_spare;
  spare_ = s.spare;
}

}  // namespace hrlnav
