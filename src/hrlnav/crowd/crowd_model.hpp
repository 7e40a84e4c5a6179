#pragma once
// How pedestrians choose their velocity each step: ORCA (the default), the social
// force model, or a model registered under a prefix (the learned crowd of the paper,
// "learned:POLICY.pt", registered by the baselines library).
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hrlnav/crowd/orca.hpp"
#include "hrlnav/geometry/shapes.hpp"
#include "hrlnav/map/cost_map.hpp"
#include "hrlnav/sensor/grid_ray_caster.hpp"

namespace hrlnav {

/// What a crowd model sees of one pedestrian.
struct CrowdAgent {
  Vec2 position;
  Vec2 velocity;
  Vec2 preferred_velocity;  ///< towards the next waypoint at the preferred speed
  double radius = 0.0;
  double max_speed = 0.0;
  double heading = 0.0;          ///< rad, the way the person faces
  std::optional<Vec2> waypoint;  ///< the next point of its route; none once it is walked
};

/// What the crowd sees of the world: the static map, other moving things that do
/// not take part in the crowd model (the robot), and the step.
struct CrowdContext {
  const CostMap* map = nullptr;
  std::vector<OrcaNeighbour> others;  ///< e.g. the robot, with responsibility 1
  double dt = 0.2;
  /// For models that sense like a robot: the map's ray caster, every agent's body
  /// (index-aligned with the agents) and the robot's.
  const GridRayCaster* caster = nullptr;
  std::vector<OrientedBox> bodies;
  std::optional<OrientedBox> robot;
};

class CrowdModel {
 public:
  virtual ~CrowdModel() = default;
  /// New velocities, one per agent.
  virtual std::vector<Vec2> velocities(const std::vector<CrowdAgent>& agents, const CrowdContext& context) = 0;
  virtual std::unique_ptr<CrowdModel> clone() const = 0;
  /// A new episode begins (a model with memory, e.g. of past scans, forgets it).
  virtual void reset() {}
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

/// Makes the model of a registered prefix from what follows "prefix:" (e.g. a file).
using CrowdModelFactory = std::function<std::unique_ptr<CrowdModel>(const std::string& argument)>;
/// Registers `factory` for names "prefix:ARGUMENT" (e.g. "learned"), replacing an earlier
/// one of the same prefix. Not thread-safe: register at start-up.
void register_crowd_model(const std::string& prefix, CrowdModelFactory factory);

/// The names a user may give, for messages: "orca, social-force, learned:...".
std::string crowd_model_choices();

/// Whether `name` is one of kCrowdModelNames or "prefix:ARGUMENT" of a registered prefix.
bool is_crowd_model(const std::string& name);

/// The model called `name` (its defaults; a registered prefix's factory for
/// "prefix:ARGUMENT"); std::invalid_argument naming the name and the choices otherwise.
std::unique_ptr<CrowdModel> make_crowd_model(const std::string& name);

}  // namespace hrlnav
