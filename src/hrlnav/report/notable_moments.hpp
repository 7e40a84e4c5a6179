#pragma once
// The moments of one episode at which an explanation is worth reading, picked
// from what surrounded the robot (PAPER.md §7, Fig. 9): open space, a narrow
// passage, a crowd, near the goal.
#include <cstddef>
#include <string>
#include <vector>

#include "hrlnav/eval/evaluation.hpp"

namespace hrlnav {

struct NotableMoment {
  std::size_t pose = 0;  ///< index into the episode's poses (and its explanations)
  std::string what;      ///< "open space", "narrow passage", "crowd" or "near goal"
};

struct NotableMomentRules {
  double near_goal_m = 3.0;        ///< goal distance that counts as near (and excludes the others)
  double crowd_gap_m = 1.5;        ///< a pedestrian at most this close makes a crowd moment
  double pedestrian_free_m = 2.5;  ///< no pedestrian nearer for open space / narrow passage
  double narrow_width_m = 3.0;     ///< passage width below which it is narrow
  double open_clearance_m = 2.0;   ///< clearance above which it is open space
};

/// At most one moment of each kind, in time order; a kind whose condition never
/// holds is left out. Only poses that have an explanation (all but the last) count.
std::vector<NotableMoment> notable_moments(const std::vector<PoseContext>& context,
                                           const NotableMomentRules& rules = {});

}  // namespace hrlnav
