#include "conversions.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace hrlnav::python {

int observation_size(int rays) { return rays + 4; }

void write_observation(const Observation& obs, float* out) {
  std::copy(obs.scan.begin(), obs.scan.end(), out);
  float* tail = out + obs.scan.size();
  tail[0] = static_cast<float>(obs.velocity.v);
  tail[1] = static_cast<float>(obs.velocity.w);
  tail[2] = static_cast<float>(obs.goal_distance);
  tail[3] = static_cast<float>(obs.goal_angle);
}

Observation observation_from_flat(const py::array_t<float, py::array::c_style | py::array::forcecast>& flat, int rays) {
  if (flat.ndim() != 1 || flat.shape(0) != observation_size(rays)) {
    throw std::invalid_argument(
        fmt::format("observation: expected a flat array of {} values ({} rays, v, w, goal "
                    "distance, goal bearing), got shape ({})",
                    observation_size(rays), rays, flat.ndim() == 1 ? std::to_string(flat.shape(0)) : "not 1-d"));
  }
  const float* p = flat.data();
  for (py::ssize_t i = 0; i < flat.shape(0); ++i) {
    if (!std::isfinite(p[i])) throw std::invalid_argument(fmt::format("observation: value {} is not finite", i));
  }
  Observation obs;
  obs.scan.assign(p, p + rays);
  obs.velocity = {p[rays], p[rays + 1]};
  obs.goal_distance = p[rays + 2];
  obs.goal_angle = p[rays + 3];
  return obs;
}

namespace {

std::pair<py::array_t<float>, py::array_t<float>> bounds_of(const std::vector<BoxSpace>& parts) {
  std::vector<float> low, high;
  for (const BoxSpace& b : parts) {
    low.insert(low.end(), b.low.begin(), b.low.end());
    high.insert(high.end(), b.high.begin(), b.high.end());
  }
  return {py::array_t<float>(static_cast<py::ssize_t>(low.size()), low.data()),
          py::array_t<float>(static_cast<py::ssize_t>(high.size()), high.data())};
}

}  // namespace

std::pair<py::array_t<float>, py::array_t<float>> observation_bounds(const NavEnv& env) {
  return bounds_of(env.observation_space());
}

std::pair<py::array_t<float>, py::array_t<float>> action_bounds(const NavEnv& env) {
  return bounds_of({env.action_space()});
}

Twist twist_from(const py::handle& action, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(action);
  if (!a || a.size() != 2) throw std::invalid_argument(fmt::format("{}: expected two numbers (v, w)", what));
  const Twist t{a.data()[0], a.data()[1]};
  if (!std::isfinite(t.v) || !std::isfinite(t.w)) throw std::invalid_argument(fmt::format("{}: not finite", what));
  return t;
}

SkillVector skill_from(const py::handle& skill) {
  if (py::isinstance<py::str>(skill)) return parse_skill(skill.cast<std::string>());
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(skill);
  if (!a || a.size() != 5) {
    throw std::invalid_argument(
        "skill: expected a name (goal-oriented, socially-aware, safe, mild) or five weights "
        "(crash, progress, forward, rotation, discomfort)");
  }
  SkillVector w{};
  for (std::size_t i = 0; i < w.size(); ++i) {
    w[i] = a.data()[i];
    if (!(w[i] >= 0.0 && w[i] <= kSkillWeightMax)) {
      throw std::invalid_argument(
          fmt::format("skill: {} weight {} is outside [0, {}]", kSkillNames[i], w[i], kSkillWeightMax));
    }
  }
  return w;
}

py::dict info_dict(const StepInfo& info, const RewardTerms& terms) {
  py::dict d, by_name;
  for (const auto& [name, field] : kTermFields) by_name[name] = terms.*field;
  d["terms"] = by_name;
  d["distance_to_goal"] = info.distance_to_goal;
  for (const auto& [name, flag] : kInfoFlags) d[name] = info.*flag;
  d["step"] = info.step;
  return d;
}

Scenario scenario_from(const std::string& name_or_file, const std::vector<std::string>& map_path,
                       const std::optional<std::string>& crowd) {
  Scenario s = resolve_scenario(name_or_file, MapSearchPath(map_path.begin(), map_path.end()));
  if (crowd) {
    if (!is_crowd_model(*crowd))
      throw std::invalid_argument("crowd: unknown crowd model '" + *crowd + "' (" + crowd_model_choices() + ")");
    s.crowd_model = *crowd;
  }
  return s;
}

}  // namespace hrlnav::python
