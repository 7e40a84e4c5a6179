#pragma once
// LONG's reward (Long et al. 2018, eq. 2-4; PAPER.md §6), the sum of three terms:
// +15 on arrival, else 2.5 x the progress towards the goal; -15 on a collision; and
// -0.1 |w| while turning faster than 0.7 rad/s. Their robots turn at up to 1 rad/s; ours at w_max
// (0.64 rad/s), which never exceeds 0.7, so the threshold is kept as Long's share of
// the turn-rate limit (0.7 w_max; docs/PAPER.md says so).
#include "hrlnav/sim/nav_env.hpp"

namespace hrlnav {

struct LongReward {
  double arrival = 15.0;
  double collision = 15.0;                ///< paid as a penalty
  double progress = 2.5;                  ///< per metre of goal distance gained
  double rotation = 0.1;                  ///< per rad/s of |w| above the threshold
  double rotation_threshold_share = 0.7;  ///< of the robot's w_max
};

/// The reward of one step; `w_max` is the robot's turn-rate limit (rad/s).
double long_reward(const LongReward& reward, const StepResult& step, double w_max);

}  // namespace hrlnav
