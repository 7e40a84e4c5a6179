#include "hrlnav/skills/skill_vector.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hrlnav {

SkillVector random_skill(Rng& rng, const SkillVector& low, const SkillVector& high) {
  SkillVector w{};
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = rng.uniform(low[i], high[i]);
  return w;
}

SkillVector parse_skill(const std::string& text) {
  if (text == "goal-oriented") return {0.0, 0.2, 0.1, 0.0, 0.0};
  if (text == "socially-aware") return {0.1, 0.0, 0.0, 0.1, 0.2};
  if (text == "safe") return {0.2, 0.0, 0.0, 0.1, 0.1};
  if (text == "mild") return {0.1, 0.1, 0.1, 0.2, 0.0};
  if (text.rfind("w=", 0) == 0) {
    SkillVector w{};
    std::istringstream in(text.substr(2));
    std::string item;
    std::size_t n = 0;
    while (std::getline(in, item, ',')) {
      if (n >= w.size()) {
        ++n;
        break;
      }
      std::size_t used = 0;
      double value = 0;
      try {
        value = std::stod(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != item.size() || !std::isfinite(value) || value < 0.0 || value > kSkillWeightMax) {
        throw std::invalid_argument("skill '" + text + "': weight '" + item + "' is not a number in [0, 0.2]");
      }
      w[n++] = value;
    }
    if (n != w.size()) {
      throw std::invalid_argument("skill '" + text +
                                  "': expected five weights w=crash,progress,forward,rotation,discomfort");
    }
    return w;
  }
  throw std::invalid_argument("skill '" + text +
                              "': expected goal-oriented, socially-aware, safe, mild or w=a,b,c,d,e");
}

double skill_penalty_rate(const RewardTerms& t, const SkillVector& w) {
  return w[3] * t.rotation + w[4] * t.discomfort;
}

double skill_reward(const RewardTerms& t, const SkillVector& w, double scale, double arrival_credit) {
  return scale * (t.success * (1.0 + w[2] * arrival_credit) - w[0] * t.crash + w[1] * t.progress + w[2] * t.forward -
                  w[3] * t.rotation - w[4] * t.discomfort);
}

}  // namespace hrlnav
