#include "hrlnav/skills/run_state.hpp"

#include "hrlnav/core/error.hpp"
#include "hrlnav/learn/policy.hpp"

namespace hrlnav {

nlohmann::json rng_to_json(const Rng& rng) {
  const Rng::State s = rng.state();
  return {{"words", {s.words[0], s.words[1], s.words[2], s.words[3]}}, {"has_spare", s.has_spare}, {"spare", s.spare}};
}

Rng rng_from_json(const nlohmann::json& j, const std::string& source) {
  try {
    Rng::State s{};
    for (int i = 0; i < 4; ++i) s.words[i] = j.at("words").at(static_cast<std::size_t>(i)).get<std::uint64_t>();
    s.has_spare = j.at("has_spare").get<bool>();
    s.spare = j.at("spare").get<double>();
    Rng rng;
    rng.set_state(s);
    return rng;
  } catch (const nlohmann::json::exception&) {
    throw InputError(source, "state.rng", "missing or malformed");
  }
}

nlohmann::json best_to_json(const BestEvaluation& b) {
  return {{"epoch", b.epoch}, {"success", b.success}, {"collision", b.collision}};
}

BestEvaluation best_from_json(const nlohmann::json& j, const std::string& source) {
  try {
    return {j.at("epoch").get<int>(), j.at("success").get<double>(), j.at("collision").get<double>()};
  } catch (const nlohmann::json::exception&) {
    throw InputError(source, "state.best", "missing or malformed");
  }
}

BestEvaluation read_best(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return {};
  const learn::Policy policy = learn::Policy::load(file);
  try {
    const nlohmann::json& e = policy.info().at("evaluation");
    return {e.at("epoch").get<int>(), e.at("success").get<double>(), e.at("collision").get<double>()};
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string(), "info.evaluation", "missing or malformed");
  }
}

}  // namespace hrlnav
