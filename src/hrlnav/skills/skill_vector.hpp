#pragma once
// The skill vector of PAPER.md §4: five reward weights, each in [0, 0.2], in the
// order [crash, progress, forward, rotation, discomfort]; and the paper's four
// named fixed skills.
#include <array>
#include <string>

#include "hrlnav/core/random.hpp"
#include "hrlnav/sim/nav_env.hpp"

namespace hrlnav {

using SkillVector = std::array<double, 5>;

inline constexpr double kSkillWeightMax = 0.2;
inline const std::array<std::string, 5> kSkillNames = {"crash", "progress", "forward", "rotation", "discomfort"};

/// Each weight drawn from U[low[i], high[i]]; by default U[0, 0.2] (the training distribution).
SkillVector random_skill(Rng& rng, const SkillVector& low = {0, 0, 0, 0, 0},
                         const SkillVector& high = {kSkillWeightMax, kSkillWeightMax, kSkillWeightMax, kSkillWeightMax,
                                                    kSkillWeightMax});

/// "goal-oriented", "socially-aware", "safe", "mild" (PAPER.md §6), or
/// "w=a,b,c,d,e". Throws std::invalid_argument naming the text otherwise.
SkillVector parse_skill(const std::string& text);

/// The per-step reward of the reference: scale * (success - w_crash crash +
/// w_progress progress + w_forward v - w_rotation w^2 - w_discomfort discomfort).
/// The forward term is a living reward: an agent that drives on forever earns more
/// than one that arrives and ends its episode. `arrival_credit` (in metres per
/// second times steps; 0 in the reference) pays that forgone term once on arrival:
/// success adds scale * w_forward * arrival_credit, and v_max / (1 - gamma) makes
/// arriving worth driving on at full speed forever.
double skill_reward(const RewardTerms& terms, const SkillVector& skill, double scale = 15.0,
                    double arrival_credit = 0.0);

/// The per-step penalties of `terms` under `skill`, unscaled: w_rotation * w^2 +
/// w_discomfort * p (what a crash that ends the episode stops paying).
double skill_penalty_rate(const RewardTerms& terms, const SkillVector& skill);

}  // namespace hrlnav
