#include "hrlnav/learn/transition_log.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <c10/util/Half.h>

#include "hrlnav/core/error.hpp"

namespace hrlnav::learn {

namespace {

constexpr std::uint32_t kMagic = 0x4c545248;  // "HRTL"
constexpr std::uint32_t kVersion = 1;

template <class T>
void put(std::vector<std::uint8_t>& out, const T* data, std::size_t n) {
  const std::size_t at = out.size();
  out.resize(at + n * sizeof(T));
  if (n > 0) std::memcpy(&out[at], data, n * sizeof(T));
}

template <class T>
void put(std::vector<std::uint8_t>& out, T value) {
  put(out, &value, 1);
}

/// Reads the log's fields in order, naming the first one the bytes run out in.
class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, const std::string& source) : bytes_(bytes), source_(source) {}
  template <class T>
  void get(T* data, std::size_t n, const char* field) {
    if (n > (bytes_.size() - at_) / sizeof(T)) throw InputError(source_, field, "the transition log is truncated");
    if (n == 0) return;  // an empty vector's data() may be null
    std::memcpy(data, bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
  }
  template <class T>
  T get(const char* field) {
    T value{};
    get(&value, 1, field);
    return value;
  }
  bool done() const noexcept { return at_ == bytes_.size(); }

 private:
  std::span<const std::uint8_t> bytes_;
  const std::string& source_;
  std::size_t at_ = 0;
};

void check_width(std::size_t got, int want, const char* what) {
  if (got != static_cast<std::size_t>(want)) {
    throw std::invalid_argument(std::string("transition log: ") + what + " has " + std::to_string(got) +
                                " values, expected " + std::to_string(want));
  }
}

}  // namespace

void TransitionLog::record_observation(const ObservationView& obs) {
  check_width(obs.signal.size(), layout_.signal_length, "signal");
  check_width(obs.features.size(), layout_.feature_dim, "features");
  check_width(obs.achieved.size(), layout_.achieved_dim, "achieved");
  std::transform(obs.signal.begin(), obs.signal.end(), std::back_inserter(signal_),
                 [](float x) { return c10::Half(x).x; });
  features_.insert(features_.end(), obs.features.begin(), obs.features.end());
  achieved_.insert(achieved_.end(), obs.achieved.begin(), obs.achieved.end());
}

void TransitionLog::begin_episode(int stream, const ObservationView& first) {
  record_observation(first);
  calls_.push_back({stream, 0, 0, 0, 0.0F});
}

void TransitionLog::add_step(int stream, std::span<const float> action, float reward, bool terminal,
                             const ObservationView& next, bool episode_over) {
  check_width(action.size(), layout_.action_dim, "action");
  record_observation(next);
  action_.insert(action_.end(), action.begin(), action.end());
  calls_.push_back({stream, 1, static_cast<std::uint8_t>(terminal), static_cast<std::uint8_t>(episode_over), reward});
  ++steps_;
}

int TransitionLog::streams() const noexcept {
  int n = 0;
  for (const Call& c : calls_) n = std::max(n, c.stream + 1);
  return n;
}

void TransitionLog::clear() {
  calls_.clear();
  signal_.clear();
  features_.clear();
  achieved_.clear();
  action_.clear();
  steps_ = 0;
}

void TransitionLog::replay_into(ReplayBuffer& buffer, int stream_offset) const {
  const auto l = static_cast<std::size_t>(layout_.signal_length), d = static_cast<std::size_t>(layout_.feature_dim),
             g = static_cast<std::size_t>(layout_.achieved_dim), a = static_cast<std::size_t>(layout_.action_dim);
  std::vector<float> signal(l);
  std::size_t step = 0;
  for (std::size_t k = 0; k < calls_.size(); ++k) {
    const Call& c = calls_[k];
    std::transform(signal_.begin() + static_cast<std::ptrdiff_t>(k * l),
                   signal_.begin() + static_cast<std::ptrdiff_t>((k + 1) * l), signal.begin(),
                   [](std::uint16_t bits) { return static_cast<float>(c10::Half(bits, c10::Half::from_bits())); });
    const ObservationView view{signal, {features_.data() + k * d, d}, {achieved_.data() + k * g, g}};
    if (c.step == 0) {
      buffer.begin_episode(c.stream + stream_offset, view);
    } else {
      buffer.add_step(c.stream + stream_offset, {action_.data() + step * a, a}, c.reward, c.terminal != 0, view,
                      c.over != 0);
      ++step;
    }
  }
}

std::vector<std::uint8_t> TransitionLog::to_bytes() const {
  std::vector<std::uint8_t> out;
  put(out, kMagic);
  put(out, kVersion);
  for (const int v : {layout_.signal_length, layout_.feature_dim, layout_.action_dim, layout_.achieved_dim}) {
    put(out, static_cast<std::int32_t>(v));
  }
  put(out, static_cast<std::uint64_t>(calls_.size()));
  put(out, static_cast<std::uint64_t>(steps_));
  for (const Call& c : calls_) {
    put(out, c.stream);
    put(out, c.step);
    put(out, c.terminal);
    put(out, c.over);
    put(out, c.reward);
  }
  put(out, signal_.data(), signal_.size());
  put(out, features_.data(), features_.size());
  put(out, achieved_.data(), achieved_.size());
  put(out, action_.data(), action_.size());
  return out;
}

TransitionLog TransitionLog::from_bytes(std::span<const std::uint8_t> bytes, ReplayLayout layout,
                                        const std::string& source) {
  Reader in(bytes, source);
  if (in.get<std::uint32_t>("magic") != kMagic) throw InputError(source, "magic", "not a transition log");
  if (const auto v = in.get<std::uint32_t>("version"); v != kVersion) {
    throw InputError(source, "version", "is " + std::to_string(v) + ", expected " + std::to_string(kVersion));
  }
  const std::int32_t dims[] = {in.get<std::int32_t>("layout"), in.get<std::int32_t>("layout"),
                               in.get<std::int32_t>("layout"), in.get<std::int32_t>("layout")};
  if (dims[0] != layout.signal_length || dims[1] != layout.feature_dim || dims[2] != layout.action_dim ||
      dims[3] != layout.achieved_dim) {
    throw InputError(source, "layout", "is not this run's (another task or network)");
  }
  TransitionLog log(layout);
  const auto calls = in.get<std::uint64_t>("calls");
  const auto steps = in.get<std::uint64_t>("steps");
  if (calls > bytes.size() || steps > calls) throw InputError(source, "calls", "counts beyond the log's size");
  log.calls_.resize(calls);
  std::uint64_t step_calls = 0;
  for (Call& c : log.calls_) {
    in.get(&c.stream, 1, "calls");
    in.get(&c.step, 1, "calls");
    in.get(&c.terminal, 1, "calls");
    in.get(&c.over, 1, "calls");
    in.get(&c.reward, 1, "calls");
    if (c.stream < 0 || c.step > 1) throw InputError(source, "calls", "a call with a negative stream or unknown kind");
    step_calls += c.step;
  }
  if (step_calls != steps) throw InputError(source, "steps", "does not match the recorded calls");
  log.steps_ = static_cast<std::int64_t>(steps);
  const auto rows = static_cast<std::size_t>(calls);
  log.signal_.resize(rows * static_cast<std::size_t>(layout.signal_length));
  log.features_.resize(rows * static_cast<std::size_t>(layout.feature_dim));
  log.achieved_.resize(rows * static_cast<std::size_t>(layout.achieved_dim));
  log.action_.resize(static_cast<std::size_t>(steps) * static_cast<std::size_t>(layout.action_dim));
  in.get(log.signal_.data(), log.signal_.size(), "signal");
  in.get(log.features_.data(), log.features_.size(), "features");
  in.get(log.achieved_.data(), log.achieved_.size(), "achieved");
  in.get(log.action_.data(), log.action_.size(), "action");
  if (!in.done()) throw InputError(source, "size", "bytes beyond the log's end");
  return log;
}

}  // namespace hrlnav::learn
