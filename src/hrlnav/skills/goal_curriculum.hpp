#pragma once
// A curriculum over goal distance for training: the first episodes get near goals,
// so arrivals (rare at 10-20 m for an untrained policy) are seen early and often;
// the range then widens linearly to the scenario's own. Depends on the epoch alone,
// so a resumed run continues the same schedule.
#include <utility>

namespace hrlnav {

struct GoalCurriculum {
  int epochs = 0;          ///< epochs until the scenario's range is reached (0: no curriculum)
  double start_min = 2.0;  ///< m, the first epoch's range
  double start_max = 6.0;
};

/// The (min, max) goal distance for `epoch` (from 0): `start` at epoch 0, the
/// scenario's (final_min, final_max) from epoch `curriculum.epochs` on.
std::pair<double, double> goal_distance_range(const GoalCurriculum& curriculum, double final_min, double final_max,
                                              int epoch);

}  // namespace hrlnav
