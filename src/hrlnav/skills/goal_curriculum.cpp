#include "hrlnav/skills/goal_curriculum.hpp"

#include <algorithm>

namespace hrlnav {

std::pair<double, double> goal_distance_range(const GoalCurriculum& curriculum, double final_min, double final_max,
                                              int epoch) {
  if (curriculum.epochs <= 0 || epoch >= curriculum.epochs) return {final_min, final_max};
  const double t = static_cast<double>(std::max(epoch, 0)) / curriculum.epochs;
  return {curriculum.start_min + t * (final_min - curriculum.start_min),
          curriculum.start_max + t * (final_max - curriculum.start_max)};
}

}  // namespace hrlnav
