#pragma once
// The processes of a distributed training run as threads of one test: the
// collective operations of CollectorLink over a mutex, so that the learner/collector
// protocol is tested without an MPI launcher (and under the sanitizers).
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "hrlnav/skills/collector_link.hpp"

namespace hrlnav::testing {

class ThreadLinks {
 public:
  explicit ThreadLinks(int ranks) : state_(std::make_shared<State>(ranks)) {
    for (int r = 0; r < ranks; ++r) links_.push_back(std::make_unique<Link>(state_, r));
  }
  const CollectorLink& rank(int r) const { return *links_.at(static_cast<std::size_t>(r)); }

 private:
  struct State {
    explicit State(int n) : ranks(n), read(static_cast<std::size_t>(n), 0), posted(static_cast<std::size_t>(n)) {}
    int ranks;
    std::mutex mutex;
    std::condition_variable changed;
    std::uint64_t generation = 0;  // broadcasts so far
    std::vector<std::uint64_t> read;
    std::vector<std::uint8_t> message;
    std::vector<std::unique_ptr<std::vector<std::uint8_t>>> posted;  // gather contributions
    std::string aborted;  // as MPI_Abort ends every process, every waiting rank throws this
  };

  class Link : public CollectorLink {
   public:
    Link(std::shared_ptr<State> state, int rank) : state_(std::move(state)), rank_(rank) {}
    int rank() const override { return rank_; }
    int ranks() const override { return state_->ranks; }
    std::vector<std::uint8_t> broadcast(const std::vector<std::uint8_t>& from_root) const override {
      State& s = *state_;
      std::unique_lock lock(s.mutex);
      const auto r = static_cast<std::size_t>(rank_);
      if (rank_ == 0) {
        wait(lock, [&] {
          for (int k = 1; k < s.ranks; ++k)
            if (s.read[static_cast<std::size_t>(k)] != s.generation) return false;
          return true;
        });
        s.message = from_root;
        ++s.generation;
        s.read[0] = s.generation;
        s.changed.notify_all();
        return from_root;
      }
      wait(lock, [&] { return s.generation > s.read[r]; });
      ++s.read[r];
      s.changed.notify_all();
      return s.message;
    }
    std::vector<std::vector<std::uint8_t>> gather(const std::vector<std::uint8_t>& mine) const override {
      State& s = *state_;
      std::unique_lock lock(s.mutex);
      const auto r = static_cast<std::size_t>(rank_);
      if (rank_ != 0) {
        wait(lock, [&] { return s.posted[r] == nullptr; });
        s.posted[r] = std::make_unique<std::vector<std::uint8_t>>(mine);
        s.changed.notify_all();
        return {};
      }
      wait(lock, [&] {
        for (int k = 1; k < s.ranks; ++k)
          if (s.posted[static_cast<std::size_t>(k)] == nullptr) return false;
        return true;
      });
      std::vector<std::vector<std::uint8_t>> all{mine};
      for (int k = 1; k < s.ranks; ++k) {
        all.push_back(std::move(*s.posted[static_cast<std::size_t>(k)]));
        s.posted[static_cast<std::size_t>(k)].reset();
      }
      s.changed.notify_all();
      return all;
    }
    [[noreturn]] void abort(const std::string& message) const override {
      {
        const std::lock_guard lock(state_->mutex);
        state_->aborted = message;
      }
      state_->changed.notify_all();
      throw std::runtime_error("aborted: " + message);
    }

   private:
    template <class Ready>
    void wait(std::unique_lock<std::mutex>& lock, const Ready& ready) const {
      state_->changed.wait(lock, [&] { return !state_->aborted.empty() || ready(); });
      if (!state_->aborted.empty()) throw std::runtime_error("aborted: " + state_->aborted);
    }

    std::shared_ptr<State> state_;
    int rank_;
  };

  std::shared_ptr<State> state_;
  std::vector<std::unique_ptr<Link>> links_;
};

}  // namespace hrlnav::testing
