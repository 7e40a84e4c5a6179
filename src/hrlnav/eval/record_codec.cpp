#include "hrlnav/eval/record_codec.hpp"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace hrlnav {

NLOHMANN_JSON_SERIALIZE_ENUM(Outcome, {{Outcome::kSuccess, "success"},
                                       {Outcome::kCollision, "collision"},
                                       {Outcome::kTimeout, "timeout"}})
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Pose2, x, y, theta)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LayerCounter, name, summary_key, counts_steps, value)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LayerReport, name, label, settings, counters)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(EpisodeResult, seed, outcome, steps, time_s, path_length_m, collisions, layers)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PoseContext, clearance_m, passage_width_m, pedestrian_gap_m, goal_distance_m)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(EpisodeRecord, episode, result, min_pedestrian_distance_m, personal_space_intrusions,
                                   discomfort_time_s, min_clearance_m, collision_while_stopped,
                                   collision_with_pedestrian, mean_abs_turn_rad_s, goal_alignment, trajectory, context,
                                   explanations)

std::vector<std::uint8_t> encode_records(const std::vector<EpisodeRecord>& records) {
  return nlohmann::json::to_cbor(nlohmann::json(records));
}

std::vector<EpisodeRecord> decode_records(const std::vector<std::uint8_t>& bytes, const std::string& source) {
  try {
    return nlohmann::json::from_cbor(bytes).get<std::vector<EpisodeRecord>>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(source + ": not a list of evaluated episodes (" + e.what() + ")");
  }
}

}  // namespace hrlnav
