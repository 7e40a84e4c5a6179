#include "hrlnav/learn/replay_buffer.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

#include <c10/util/Half.h>
#include <torch/torch.h>

#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/core/error.hpp"

namespace hrlnav::learn {

namespace {

std::uint16_t to_half_bits(float x) { return c10::Half(x).x; }

template <class T>
T* row_ptr(std::vector<T>& v, std::int64_t row, int width) {
  return v.data() + row * width;
}
template <class T>
const T* row_ptr(const std::vector<T>& v, std::int64_t row, int width) {
  return v.data() + row * width;
}

void check_width(std::size_t got, int want, const char* what) {
  if (got != static_cast<std::size_t>(want)) {
    throw std::invalid_argument(std::string("replay buffer: ") + what + " has " + std::to_string(got) +
                                " values, expected " + std::to_string(want));
  }
}

}  // namespace

TransitionBatch TransitionBatch::to(torch::Device device) const {
  if (device == torch::kCPU) return *this;
  return {signal.to(device),        features.to(device),   action.to(device),
          reward.to(device),        terminal.to(device),   next_signal.to(device),
          next_features.to(device), relabelled.to(device), discount.defined() ? discount.to(device) : discount};
}

ReplayBuffer::ReplayBuffer(ReplayLayout layout, std::int64_t capacity, int streams) : layout_(layout) {
  if (streams < 1) throw std::invalid_argument("replay buffer: needs at least one stream");
  if (layout.signal_length < 0 || layout.feature_dim < 0 || layout.action_dim < 1 || layout.achieved_dim < 0) {
    throw std::invalid_argument("replay buffer: invalid layout");
  }
  rows_per_stream_ = capacity / streams;
  if (rows_per_stream_ < 2) throw std::invalid_argument("replay buffer: capacity too small for the number of streams");
  streams_.resize(static_cast<std::size_t>(streams));
  const auto rows = static_cast<std::size_t>(rows_per_stream_ * streams);
  signal_.resize(rows * static_cast<std::size_t>(layout.signal_length));
  features_.resize(rows * static_cast<std::size_t>(layout.feature_dim));
  achieved_.resize(rows * static_cast<std::size_t>(layout.achieved_dim));
  action_.resize(rows * static_cast<std::size_t>(layout.action_dim));
  reward_.resize(rows);
  terminal_.resize(rows);
  has_transition_.resize(rows);
  episode_last_.assign(rows, -1);
}

std::size_t ReplayBuffer::bytes_per_row() const noexcept {
  return sizeof(std::uint16_t) * static_cast<std::size_t>(layout_.signal_length) +
         sizeof(float) * static_cast<std::size_t>(layout_.feature_dim + layout_.achieved_dim + layout_.action_dim + 1) +
         2 + sizeof(std::int64_t);
}

std::int64_t ReplayBuffer::row_index(int stream, std::int64_t absolute) const noexcept {
  return static_cast<std::int64_t>(stream) * rows_per_stream_ + absolute % rows_per_stream_;
}

std::int64_t ReplayBuffer::transitions() const noexcept {
  std::int64_t n = 0;
  for (const Stream& s : streams_) n += s.transitions;
  return n;
}

void ReplayBuffer::write_observation(int stream, const ObservationView& obs) {
  check_width(obs.signal.size(), layout_.signal_length, "signal");
  check_width(obs.features.size(), layout_.feature_dim, "features");
  check_width(obs.achieved.size(), layout_.achieved_dim, "achieved");
  Stream& s = streams_.at(static_cast<std::size_t>(stream));
  const std::int64_t row = row_index(stream, s.head);
  if (has_transition_[static_cast<std::size_t>(row)]) --s.transitions;  // overwriting the oldest row
  has_transition_[static_cast<std::size_t>(row)] = 0;
  std::transform(obs.signal.begin(), obs.signal.end(), row_ptr(signal_, row, layout_.signal_length), to_half_bits);
  std::copy(obs.features.begin(), obs.features.end(), row_ptr(features_, row, layout_.feature_dim));
  std::copy(obs.achieved.begin(), obs.achieved.end(), row_ptr(achieved_, row, layout_.achieved_dim));
  episode_last_[static_cast<std::size_t>(row)] = -1;
  ++s.head;
  s.written = s.head;
}

void ReplayBuffer::close_episode(int stream) {
  Stream& s = streams_[static_cast<std::size_t>(stream)];
  if (s.episode_start < 0) return;
  const std::int64_t last = s.head - 1;
  const std::int64_t first = std::max(s.episode_start, s.head - rows_per_stream_);
  for (std::int64_t a = first; a <= last; ++a) episode_last_[static_cast<std::size_t>(row_index(stream, a))] = last;
  s.episode_start = -1;
}

void ReplayBuffer::begin_episode(int stream, const ObservationView& first) {
  close_episode(stream);
  Stream& s = streams_.at(static_cast<std::size_t>(stream));
  s.episode_start = s.head;
  write_observation(stream, first);
}

void ReplayBuffer::add_step(int stream, std::span<const float> action, float reward, bool terminal,
                            const ObservationView& next, bool episode_over) {
  Stream& s = streams_.at(static_cast<std::size_t>(stream));
  if (s.episode_start < 0) throw std::logic_error("replay buffer: add_step before begin_episode");
  check_width(action.size(), layout_.action_dim, "action");
  const std::int64_t row = row_index(stream, s.head - 1);
  std::copy(action.begin(), action.end(), row_ptr(action_, row, layout_.action_dim));
  reward_[static_cast<std::size_t>(row)] = reward;
  terminal_[static_cast<std::size_t>(row)] = terminal ? 1 : 0;
  write_observation(stream, next);  // first, so the ring never drops this row's successor
  has_transition_[static_cast<std::size_t>(row)] = 1;
  ++s.transitions;
  if (episode_over) close_episode(stream);
}

void ReplayBuffer::gather(std::int64_t row, std::int64_t next_row, std::int64_t b, TransitionBatch& out) const {
  const int l = layout_.signal_length, d = layout_.feature_dim, a = layout_.action_dim;
  std::memcpy(out.signal.data_ptr<c10::Half>() + b * l, row_ptr(signal_, row, l), sizeof(std::uint16_t) * l);
  std::memcpy(out.next_signal.data_ptr<c10::Half>() + b * l, row_ptr(signal_, next_row, l), sizeof(std::uint16_t) * l);
  std::memcpy(out.features.data_ptr<float>() + b * d, row_ptr(features_, row, d), sizeof(float) * d);
  std::memcpy(out.next_features.data_ptr<float>() + b * d, row_ptr(features_, next_row, d), sizeof(float) * d);
  std::memcpy(out.action.data_ptr<float>() + b * a, row_ptr(action_, row, a), sizeof(float) * a);
  out.reward.data_ptr<float>()[b] = reward_[static_cast<std::size_t>(row)];
  out.terminal.data_ptr<float>()[b] = terminal_[static_cast<std::size_t>(row)];
}

TransitionBatch ReplayBuffer::sample(int batch_size, Rng& rng, const GoalRelabelling* her,
                                     const MultiStep& multi_step) const {
  const std::int64_t total = transitions();
  if (total == 0) throw std::logic_error("replay buffer: sample from an empty buffer");
  if (her && (her->goal_dim < 1 || her->goal_dim > layout_.achieved_dim || !her->reward || !her->relabel_features)) {
    throw std::invalid_argument(
        "replay buffer: goal relabelling needs achieved_dim >= goal_dim >= 1 and both callbacks");
  }
  const int l = layout_.signal_length, d = layout_.feature_dim;
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat);
  const auto f16 = torch::TensorOptions().dtype(torch::kHalf);
  TransitionBatch out{torch::empty({batch_size, l}, f16),
                      torch::empty({batch_size, d}, f32),
                      torch::empty({batch_size, layout_.action_dim}, f32),
                      torch::empty({batch_size}, f32),
                      torch::empty({batch_size}, f32),
                      torch::empty({batch_size, l}, f16),
                      torch::empty({batch_size, d}, f32),
                      torch::zeros({batch_size}, torch::kBool),
                      torch::Tensor()};
  if (multi_step.steps < 1) throw std::invalid_argument("replay buffer: multi-step targets need steps >= 1");
  std::vector<float> discounts;
  if (multi_step.steps > 1)
    discounts.assign(static_cast<std::size_t>(batch_size), static_cast<float>(multi_step.gamma));
  std::vector<std::int64_t> relabel_rows, relabel_next, relabel_goal_rows, relabel_slots;
  for (std::int64_t b = 0; b < batch_size; ++b) {
    // A stream in proportion to its transitions, then a uniform row of it
    // (rejecting the rows that end an episode: ~1 in an episode length).
    std::int64_t pick = rng.uniform_int(0, total - 1);
    int stream = 0;
    while (pick >= streams_[static_cast<std::size_t>(stream)].transitions)
      pick -= streams_[static_cast<std::size_t>(stream++)].transitions;
    const Stream& s = streams_[static_cast<std::size_t>(stream)];
    const std::int64_t oldest = std::max<std::int64_t>(0, s.written - rows_per_stream_);
    std::int64_t absolute = 0;
    do {
      absolute = rng.uniform_int(oldest, s.written - 2);
    } while (!has_transition_[static_cast<std::size_t>(row_index(stream, absolute))]);
    const std::int64_t row = row_index(stream, absolute);
    const std::int64_t next_row = row_index(stream, absolute + 1);
    gather(row, next_row, b, out);
    if (her && rng.bernoulli(her->ratio)) {
      std::int64_t last = episode_last_[static_cast<std::size_t>(row)];
      if (last < 0) last = s.written - 1;  // the episode is still running
      const std::int64_t future = rng.uniform_int(absolute + 1, last);
      relabel_rows.push_back(row);
      relabel_next.push_back(next_row);
      relabel_goal_rows.push_back(row_index(stream, future));
      relabel_slots.push_back(b);
    } else if (multi_step.steps > 1) {
      // Draws nothing: the batch is the one-step batch with longer rewards.
      std::int64_t last = episode_last_[static_cast<std::size_t>(row)];
      if (last < 0) last = s.written - 1;
      double sum = reward_[static_cast<std::size_t>(row)], discount = multi_step.gamma;
      bool done = terminal_[static_cast<std::size_t>(row)] != 0;
      std::int64_t k = 1;
      for (; k < multi_step.steps && !done && absolute + k < last; ++k) {
        const auto row_k = static_cast<std::size_t>(row_index(stream, absolute + k));
        sum += discount * reward_[row_k];
        done = terminal_[row_k] != 0;
        discount *= multi_step.gamma;
      }
      if (k > 1) {
        const std::int64_t next_k = row_index(stream, absolute + k);
        std::memcpy(out.next_signal.data_ptr<c10::Half>() + b * l, row_ptr(signal_, next_k, l),
                    sizeof(std::uint16_t) * l);
        std::memcpy(out.next_features.data_ptr<float>() + b * d, row_ptr(features_, next_k, d), sizeof(float) * d);
        out.reward.data_ptr<float>()[b] = static_cast<float>(sum);
        out.terminal.data_ptr<float>()[b] = done ? 1.0F : 0.0F;
        discounts[static_cast<std::size_t>(b)] = static_cast<float>(discount);
      }
    }
  }
  if (!discounts.empty()) out.discount = torch::from_blob(discounts.data(), {batch_size}, f32).clone();
  out.signal = out.signal.to(torch::kFloat);
  out.next_signal = out.next_signal.to(torch::kFloat);
  if (!relabel_slots.empty()) {
    const auto n = static_cast<std::int64_t>(relabel_slots.size());
    const int ad = layout_.achieved_dim;
    torch::Tensor achieved = torch::empty({n, ad}, f32), next_achieved = torch::empty({n, ad}, f32);
    torch::Tensor goal = torch::empty({n, her->goal_dim}, f32);
    for (std::int64_t i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      std::memcpy(achieved.data_ptr<float>() + i * ad, row_ptr(achieved_, relabel_rows[u], ad), sizeof(float) * ad);
      std::memcpy(next_achieved.data_ptr<float>() + i * ad, row_ptr(achieved_, relabel_next[u], ad),
                  sizeof(float) * ad);
      std::memcpy(goal.data_ptr<float>() + i * her->goal_dim, row_ptr(achieved_, relabel_goal_rows[u], ad),
                  sizeof(float) * static_cast<std::size_t>(her->goal_dim));
    }
    const torch::Tensor slots = torch::from_blob(relabel_slots.data(), {n}, torch::kLong).clone();
    const RelabelledTransitions stored{
        out.features.index_select(0, slots), out.next_features.index_select(0, slots), achieved, next_achieved,
        out.reward.index_select(0, slots),   out.terminal.index_select(0, slots),      goal};
    auto [reward, terminal] = her->reward(stored);
    out.features.index_copy_(0, slots, her->relabel_features(stored.features, achieved, goal));
    out.next_features.index_copy_(0, slots, her->relabel_features(stored.next_features, next_achieved, goal));
    out.reward.index_copy_(0, slots, reward.to(torch::kFloat).reshape({n}));
    out.terminal.index_copy_(0, slots, terminal.to(torch::kFloat).reshape({n}));
    out.relabelled.index_fill_(0, slots, true);
  }
  return out;
}

// ---- snapshot --------------------------------------------------------------

namespace {

constexpr char kMagic[8] = {'H', 'R', 'L', 'N', 'R', 'B', 'U', 'F'};
// Version 1 held every row of the ring; version 2 holds each stream's filled rows only,
// so that a run's checkpoints are as large as its data, not as its capacity (at the
// reference's phase-1 budget, 605 k of 5 M rows).
constexpr std::int64_t kVersionFull = 1;
constexpr std::int64_t kVersion = 2;

/// Rows of a stream's block that hold data: all of them once its ring has wrapped.
std::int64_t filled_rows(std::int64_t written, std::int64_t rows) { return std::min(written, rows); }

/// The rows [0, used[i]) of each stream's block of `rows` rows, in stream order.
template <class T>
void write_rows(std::ofstream& out, const std::vector<T>& v, std::int64_t rows, std::span<const std::int64_t> used) {
  const std::size_t width = v.size() / static_cast<std::size_t>(rows * std::ssize(used));
  for (std::size_t i = 0; i < used.size(); ++i) {
    out.write(reinterpret_cast<const char*>(v.data() + i * static_cast<std::size_t>(rows) * width),
              static_cast<std::streamsize>(static_cast<std::size_t>(used[i]) * width * sizeof(T)));
  }
}

/// Reads what write_rows wrote; the rows past each stream's used ones are cleared.
template <class T>
void read_rows(std::ifstream& in, std::vector<T>& v, std::int64_t rows, std::span<const std::int64_t> used,
               const std::string& source, const char* field) {
  const std::size_t width = v.size() / static_cast<std::size_t>(rows * std::ssize(used));
  for (std::size_t i = 0; i < used.size(); ++i) {
    T* block = v.data() + i * static_cast<std::size_t>(rows) * width;
    const std::size_t filled = static_cast<std::size_t>(used[i]) * width;
    in.read(reinterpret_cast<char*>(block), static_cast<std::streamsize>(filled * sizeof(T)));
    if (!in) throw InputError(source, field, "file is truncated");
    std::fill(block + filled, block + static_cast<std::size_t>(rows) * width, T{});
  }
}

}  // namespace

void ReplayBuffer::save(const std::filesystem::path& path) const {
  std::vector<std::int64_t> used;
  for (const Stream& s : streams_) used.push_back(filled_rows(s.written, rows_per_stream_));
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out.write(kMagic, sizeof kMagic);
    const std::int64_t header[] = {kVersion,           layout_.signal_length, layout_.feature_dim,
                                   layout_.action_dim, layout_.achieved_dim,  rows_per_stream_,
                                   streams()};
    out.write(reinterpret_cast<const char*>(header), sizeof header);
    for (const Stream& s : streams_) {
      const std::int64_t state[] = {s.head, s.written, s.episode_start, s.transitions};
      out.write(reinterpret_cast<const char*>(state), sizeof state);
    }
    write_rows(out, signal_, rows_per_stream_, used);
    write_rows(out, features_, rows_per_stream_, used);
    write_rows(out, achieved_, rows_per_stream_, used);
    write_rows(out, action_, rows_per_stream_, used);
    write_rows(out, reward_, rows_per_stream_, used);
    write_rows(out, terminal_, rows_per_stream_, used);
    write_rows(out, has_transition_, rows_per_stream_, used);
    write_rows(out, episode_last_, rows_per_stream_, used);
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  });
}

void ReplayBuffer::load(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(source, "file", "cannot be opened");
  char magic[sizeof kMagic];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw InputError(source, "magic", "not an hrlnav replay buffer");
  std::int64_t header[7];
  in.read(reinterpret_cast<char*>(header), sizeof header);
  if (!in) throw InputError(source, "header", "file is truncated");
  const std::int64_t version = header[0];
  if (version != kVersion && version != kVersionFull)
    throw InputError(source, "version", "unsupported version " + std::to_string(version));
  const std::int64_t want[] = {layout_.signal_length, layout_.feature_dim, layout_.action_dim,
                               layout_.achieved_dim,  rows_per_stream_,    streams()};
  const char* names[] = {"signal_length", "feature_dim", "action_dim", "achieved_dim", "rows_per_stream", "streams"};
  for (int i = 0; i < 6; ++i) {
    if (header[i + 1] != want[i]) {
      throw InputError(source, names[i],
                       "is " + std::to_string(header[i + 1]) + ", this buffer has " + std::to_string(want[i]));
    }
  }
  std::vector<Stream> streams(streams_.size());
  std::vector<std::int64_t> used;
  for (Stream& s : streams) {
    std::int64_t state[4];
    in.read(reinterpret_cast<char*>(state), sizeof state);
    if (!in) throw InputError(source, "streams", "file is truncated");
    s = {state[0], state[1], state[2], state[3]};
    if (s.head < 0 || s.written != s.head || s.transitions < 0 || s.transitions > rows_per_stream_ ||
        s.episode_start < -1 || s.episode_start > s.head) {
      throw InputError(source, "streams", "inconsistent stream state");
    }
    used.push_back(version == kVersionFull ? rows_per_stream_ : filled_rows(s.written, rows_per_stream_));
  }
  // Check the size before touching the arrays, so a bad file leaves the buffer as it was.
  std::uintmax_t rows = 0;
  for (const std::int64_t u : used) rows += static_cast<std::uintmax_t>(u);
  const auto expected = static_cast<std::uintmax_t>(in.tellg()) + rows * bytes_per_row();
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size != expected) {
    throw InputError(source, "data",
                     "file has " + std::to_string(size) + " bytes, expected " + std::to_string(expected));
  }
  read_rows(in, signal_, rows_per_stream_, used, source, "signal");
  read_rows(in, features_, rows_per_stream_, used, source, "features");
  read_rows(in, achieved_, rows_per_stream_, used, source, "achieved");
  read_rows(in, action_, rows_per_stream_, used, source, "action");
  read_rows(in, reward_, rows_per_stream_, used, source, "reward");
  read_rows(in, terminal_, rows_per_stream_, used, source, "terminal");
  read_rows(in, has_transition_, rows_per_stream_, used, source, "has_transition");
  read_rows(in, episode_last_, rows_per_stream_, used, source, "episode_last");
  streams_ = std::move(streams);
}

}  // namespace hrlnav::learn
