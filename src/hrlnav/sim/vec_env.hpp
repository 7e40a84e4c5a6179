#pragma once
// N environments stepped in parallel on a thread pool. Each environment owns its
// generator and its episodes' seeds derive from (base seed, env index, episode
// number), so results are bit-identical for any thread count.
//
// With auto_reset, every slot keeps a second environment whose next episode is
// prepared in the background (world generation takes ~40 steps' time); a slot
// whose episode ends swaps it in, so one long reset does not stall the others.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "hrlnav/core/thread_pool.hpp"
#include "hrlnav/sim/nav_env.hpp"

namespace hrlnav {

struct VecEnvOptions {
  int threads = 1;
  /// An environment whose episode ended starts its next one at once (see step()).
  bool auto_reset = true;
};

/// Where one slot of a VecEnv stands: enough, with the commands its open episode has
/// taken, to put it back exactly (episodes are functions of their seed and commands).
struct VecEnvSlotState {
  std::uint64_t episode = 0;  ///< index of the active episode
  /// Goal-distance ranges the active and the prepared episode were sampled with (none: the env's own).
  std::optional<std::pair<double, double>> active_range, next_range;
};

class VecEnv {
 public:
  VecEnv(const NavEnv& prototype, int count, const VecEnvOptions& options = {});
  ~VecEnv();
  VecEnv(const VecEnv&) = delete;
  VecEnv& operator=(const VecEnv&) = delete;

  int size() const noexcept { return static_cast<int>(slots_.size()); }
  int threads() const noexcept { return pool_->size(); }

  /// Resets every environment: env i's k-th episode (k from 0) uses derive_seed(seed, i, k).
  std::vector<Observation> reset(std::uint64_t seed);
  /// Steps env i with actions[i]. With auto_reset, a slot whose episode ended
  /// starts the next at once: its result keeps the final step's terms and flags,
  /// `observation` is the new episode's first one, and the old episode's last
  /// observation is in final_observations()[i].
  std::vector<StepResult> step(std::span<const Twist> actions);

  const std::vector<Observation>& final_observations() const noexcept { return final_observations_; }
  /// The robot's pose at those final observations (e.g. the achieved goal for relabelling).
  const std::vector<Pose2>& final_poses() const noexcept { return final_poses_; }
  const NavEnv& env(int i) const { return *slots_.at(static_cast<std::size_t>(i)).active; }
  /// Goal distances for episodes prepared from now on; an episode already prepared
  /// in the background keeps the range it was sampled with (a lag of one episode).
  void set_goal_distance_range(double min_distance, double max_distance);
  /// Episodes started so far in slot i.
  std::uint64_t episodes_started(int i) const { return slots_.at(static_cast<std::size_t>(i)).episode + 1; }

  /// The seed of the last reset() or restore(), and each slot's state.
  std::uint64_t seed() const noexcept { return seed_; }
  std::vector<VecEnvSlotState> slot_states() const;
  /// Puts every slot where `slots` says, replaying `commands[i]` (the twists slot i's
  /// open episode had taken) from the episode's start; returns the observations the
  /// slots are at. Throws std::runtime_error where an episode ends during its replay
  /// (the simulation differs from the one that recorded it).
  std::vector<Observation> restore(std::uint64_t seed, std::span<const VecEnvSlotState> slots,
                                   std::span<const std::vector<Twist>> commands);

 private:
  struct Slot {
    std::unique_ptr<NavEnv> active;
    std::unique_ptr<NavEnv> next;  ///< being reset for episode+1 (auto_reset only)
    std::shared_ptr<DeferredJob> prepare;
    std::uint64_t episode = 0;  ///< index of the active episode
    std::optional<std::pair<double, double>> active_range, next_range;
  };
  void prepare_next(std::size_t k);
  void cancel_pending();

  bool auto_reset_;
  std::uint64_t seed_ = 0;
  std::optional<std::pair<double, double>> goal_range_;
  std::vector<Slot> slots_;
  std::vector<Observation> final_observations_;
  std::vector<Pose2> final_poses_;
  std::unique_ptr<ThreadPool> pool_;  // last: its workers stop before the slots go
};

}  // namespace hrlnav
