#pragma once
// The paper's Fig. 9 for one episode: its path on the map coloured by the
// explanation's dominant value (for the hierarchical agent: the skill weight that
// leads), lettered notable moments with the full explanation at each as bars, and
// every value over time.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hrlnav/eval/evaluation.hpp"
#include "hrlnav/geometry/pose.hpp"
#include "hrlnav/map/occupancy_grid.hpp"

namespace hrlnav {

struct EpisodeExplanation {
  std::string title;
  const OccupancyGrid* map = nullptr;  ///< null for per-episode worlds: no map panel
  std::optional<Vec2> goal;
  double goal_tolerance = 0.0;
  std::vector<Vec2> path;                         ///< every pose
  std::vector<PoseContext> context;               ///< per pose (may be empty: no moments)
  std::vector<std::string> names;                 ///< of the explanation values
  std::vector<std::vector<double>> explanations;  ///< per step: the decision taken at pose i
  double dt = 0.2;                                ///< seconds per step
};

/// Writes the figure as a PNG. Throws std::invalid_argument without explanations.
void write_episode_explanation(const EpisodeExplanation& episode, const std::filesystem::path& path);

}  // namespace hrlnav
