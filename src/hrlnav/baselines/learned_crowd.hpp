#pragma once
// The paper's crowd (PAPER.md §3): every pedestrian steered by a learned LONG policy
// towards the next waypoint of its route, from its own LiDAR scans of the map, the
// other people and the robot — one batched network call for the whole crowd per step.
// Crowd model "learned:POLICY.pt" (register_learned_crowd()).
//
// The policy is one trained for the robot (hrlnav train long): the person senses with
// the policy's ray count over 360 degrees out to its scan clip (6 m), its velocity input
// is its last command, and the commanded speed is scaled from the robot's range to the
// person's preferred speed. Pedestrians keeps its hard rule on top: nobody is moved into
// a wall, another person or the robot.
#include <memory>
#include <string>
#include <vector>

#include "hrlnav/baselines/long_baseline.hpp"
#include "hrlnav/crowd/crowd_model.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/sensor/lidar.hpp"

namespace hrlnav {

class LearnedCrowd : public CrowdModel {
 public:
  /// InputError naming the file and field unless `policy` is a LONG policy.
  explicit LearnedCrowd(std::shared_ptr<const learn::Policy> policy);
  LearnedCrowd(const LearnedCrowd& other);
  std::vector<Vec2> velocities(const std::vector<CrowdAgent>& agents, const CrowdContext& context) override;
  std::unique_ptr<CrowdModel> clone() const override { return std::make_unique<LearnedCrowd>(*this); }
  void reset() override { people_.clear(); }

 private:
  struct Person {
    std::unique_ptr<BaselineInputs> inputs;
    Twist last;  ///< its last command, in the robot's units (the policy's velocity input)
  };
  std::shared_ptr<const learn::Policy> policy_;
  LongMethod method_;
  Lidar lidar_;
  std::vector<Person> people_;
  std::vector<float> scan_;
  std::vector<OrientedBox> others_;
};

/// Registers the crowd model "learned:POLICY.pt" (the file found as agent specs find
/// theirs: as given, else in the installed models).
void register_learned_crowd();

}  // namespace hrlnav
