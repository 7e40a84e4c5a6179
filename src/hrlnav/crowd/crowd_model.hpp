#pragma once
// How pedestrians choose their velocity each step: ORCA (the default) or the social
// force model; a learned pedestrian policy (as in the paper) can implement the same
// interface.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "hrlnav/crowd/orca.hpp"
#include "hrlnav/map/cost_map.hpp"

namespace hrlnav {

/// What a crowd model sees of one pedestrian.
struct CrowdAgent {
  Vec2 position;
  Vec2 velocity;
  Vec2 preferred_velocity;  ///< towards the next waypoint at the preferred speed
  double radius = 0.0;
  double max_speed = 0.0;
};

/// What the crowd sees of the world: the static map, other moving things that do
/// not take part in the crowd model (the robot), and the step.
struct CrowdContext {
  const CostMap* map = nullptr;
  std::vector<OrcaNeighbour> others;  ///< e.g. the robot, with responsibility 1
  double dt = 0.2;
};

class CrowdModel {
 public:
  virtual ~CrowdModel() = default;
  /// New velocities, one per agent.
  virtual std::vector<Vec2> velocities(const std::vector<CrowdAgent>& agents, const CrowdContext& context) = 0;
  virtual std::unique_ptr<CrowdModel> clone() const = 0;
};

struct OrcaCrowdConfig {
  OrcaParams orca;
  double neighbour_distance = 5.0;  ///< m: pedestrians and others farther away are ignored
  double wall_distance = 1.0;       ///< m: obstacle cells of the cost map within this are walls
};

/// ORCA between pedestrians (reciprocal), towards the robot (pedestrians take all
/// of the avoidance) and towards walls (cells of the cost map's obstacle layer).
class OrcaCrowd : public CrowdModel {
 public:
  explicit OrcaCrowd(const OrcaCrowdConfig& config = {}) : config_(config) {}
  std::vector<Vec2> velocities(const std::vector<CrowdAgent>& agents, const CrowdContext& context) override;
  std::unique_ptr<CrowdModel> clone() const override { return std::make_unique<OrcaCrowd>(*this); }

 private:
  OrcaCrowdConfig config_;
  std::vector<OrcaNeighbour> neighbours_;
  std::vector<OrcaObstacle> walls_;
};

/// The crowd models by name, for scenario files and the command line.
inline const std::array<std::string, 2> kCrowdModelNames = {"orca", "social-force"};

/// Whether `name` is one of kCrowdModelNames.
bool is_crowd_model(const std::string& name);

/// The model called `name` with its default parameters; std::invalid_argument naming
/// the name and the choices otherwise.
std::unique_ptr<CrowdModel> make_crowd_model(const std::string& name);

}  // namespace hrlnav
