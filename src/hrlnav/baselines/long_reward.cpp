#include "hrlnav/baselines/long_reward.hpp"

#include <cmath>

namespace hrlnav {

double long_reward(const LongReward& r, const StepResult& step, double w_max) {
  // r = r_g + r_c + r_w: arrival or progress, collision, turning.
  const double goal = step.terms.success > 0.0 ? r.arrival : r.progress * step.terms.progress;
  const double collision = step.terms.crash > 0.0 ? -r.collision : 0.0;
  const double turn_rate = std::sqrt(step.terms.rotation);  // the term is w^2 of the applied command
  const double turning = turn_rate > r.rotation_threshold_share * w_max ? -r.rotation * turn_rate : 0.0;
  return goal + collision + turning;
}

}  // namespace hrlnav
