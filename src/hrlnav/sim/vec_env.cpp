#include "hrlnav/sim/vec_env.hpp"

#include <stdexcept>
#include <utility>

#include "hrlnav/core/random.hpp"

namespace hrlnav {

VecEnv::VecEnv(const NavEnv& prototype, int count, const VecEnvOptions& options) : auto_reset_(options.auto_reset) {
  if (count < 1) throw std::invalid_argument("VecEnv: count must be >= 1");
  slots_.resize(static_cast<std::size_t>(count));
  for (Slot& s : slots_) {
    s.active = std::make_unique<NavEnv>(prototype);
    if (auto_reset_) s.next = std::make_unique<NavEnv>(prototype);
  }
  final_observations_.resize(slots_.size());
  final_poses_.resize(slots_.size());
  pool_ = std::make_unique<ThreadPool>(options.threads);
}

VecEnv::~VecEnv() { cancel_pending(); }

void VecEnv::cancel_pending() {
  for (Slot& s : slots_) {
    if (s.prepare) s.prepare->cancel();
    s.prepare.reset();
  }
}

void VecEnv::prepare_next(std::size_t k) {
  Slot& s = slots_[k];
  NavEnv* next = s.next.get();
  const std::uint64_t seed = derive_seed(seed_, k, s.episode + 1);
  const auto range = s.next_range;
  s.prepare = std::make_shared<DeferredJob>([next, seed, range] {
    if (range) next->set_goal_distance_range(range->first, range->second);
    next->reset(seed);
  });
  pool_->submit_background(s.prepare);
}

void VecEnv::set_goal_distance_range(double min_distance, double max_distance) {
  check_goal_distance_range(min_distance, max_distance);
  goal_range_ = std::pair{min_distance, max_distance};
}

std::vector<Observation> VecEnv::reset(std::uint64_t seed) {
  cancel_pending();
  seed_ = seed;
  std::vector<Observation> obs(slots_.size());
  pool_->parallel_for(size(), [&](int i) {
    const auto k = static_cast<std::size_t>(i);
    slots_[k].episode = 0;
    slots_[k].active_range = goal_range_;
    if (goal_range_) slots_[k].active->set_goal_distance_range(goal_range_->first, goal_range_->second);
    obs[k] = slots_[k].active->reset(derive_seed(seed_, k, 0));
  });
  if (auto_reset_) {
    for (std::size_t k = 0; k < slots_.size(); ++k) {
      slots_[k].next_range = goal_range_;
      prepare_next(k);
    }
  }
  return obs;
}

std::vector<VecEnvSlotState> VecEnv::slot_states() const {
  std::vector<VecEnvSlotState> states;
  for (const Slot& s : slots_) states.push_back({s.episode, s.active_range, s.next_range});
  return states;
}

std::vector<Observation> VecEnv::restore(std::uint64_t seed, std::span<const VecEnvSlotState> slots,
                                         std::span<const std::vector<Twist>> commands) {
  if (slots.size() != slots_.size() || commands.size() != slots_.size()) {
    throw std::invalid_argument("VecEnv::restore: one state and one command list per environment needed");
  }
  cancel_pending();
  seed_ = seed;
  std::vector<Observation> obs(slots_.size());
  for (std::size_t k = 0; k < slots_.size(); ++k) {
    Slot& s = slots_[k];
    s.episode = slots[k].episode;
    s.active_range = slots[k].active_range;
    s.next_range = slots[k].next_range;
    if (s.active_range) s.active->set_goal_distance_range(s.active_range->first, s.active_range->second);
    obs[k] = s.active->reset(derive_seed(seed_, k, s.episode));
    for (std::size_t t = 0; t < commands[k].size(); ++t) {
      StepResult r = s.active->step(commands[k][t]);
      if (r.terminated || r.truncated) {
        throw std::runtime_error("VecEnv::restore: environment " + std::to_string(k) + "'s episode ended after " +
                                 std::to_string(t + 1) + " of " + std::to_string(commands[k].size()) +
                                 " replayed steps: this simulator is not the one that recorded it");
      }
      obs[k] = std::move(r.observation);
    }
  }
  if (auto_reset_) {
    for (std::size_t k = 0; k < slots_.size(); ++k) prepare_next(k);
  }
  return obs;
}

std::vector<StepResult> VecEnv::step(std::span<const Twist> actions) {
  if (actions.size() != slots_.size()) throw std::invalid_argument("VecEnv::step: one action per environment needed");
  std::vector<StepResult> results(slots_.size());
  pool_->parallel_for(size(), [&](int i) {
    const auto k = static_cast<std::size_t>(i);
    Slot& s = slots_[k];
    results[k] = s.active->step(actions[k]);
    if (auto_reset_ && (results[k].terminated || results[k].truncated)) {
      final_poses_[k] = s.active->pose();
      s.prepare->run_or_wait();  // usually done already, in the background
      std::swap(s.active, s.next);
      ++s.episode;
      s.active_range = s.next_range;
      s.next_range = goal_range_;
      final_observations_[k] = std::move(results[k].observation);
      results[k].observation = s.active->observation();
      prepare_next(k);
    }
  });
  return results;
}

}  // namespace hrlnav
