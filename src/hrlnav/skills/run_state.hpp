#pragma once
// Pieces of a training run's state that every trainer saves with its checkpoint:
// the run's generator and its best evaluation so far.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "hrlnav/core/random.hpp"

namespace hrlnav {

nlohmann::json rng_to_json(const Rng& rng);
/// InputError naming `source` and state.rng when `j` is not what rng_to_json wrote.
Rng rng_from_json(const nlohmann::json& j, const std::string& source);

/// The best evaluation of a run so far, the one policy_best.pt holds: a higher
/// success rate wins, then fewer collisions; a tie keeps the earlier epoch.
struct BestEvaluation {
  int epoch = 0;  ///< 0: none yet (an iteration for on-policy runs)
  double success = -1, collision = 1;
  bool beaten_by(double s, double c) const { return s > success || (s == success && c < collision); }
};

nlohmann::json best_to_json(const BestEvaluation& b);
BestEvaluation best_from_json(const nlohmann::json& j, const std::string& source);
/// The evaluation saved in a best-policy file's info (a resume continues the
/// comparison from it); none when the file does not exist.
BestEvaluation read_best(const std::filesystem::path& file);

}  // namespace hrlnav
